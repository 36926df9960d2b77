#pragma once
// Running a command (the dqsd executable, in the CLI and benchmark tests) and collecting its exit
// code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace dqsd::testing {

struct CommandResult {
  int code = -1;
  std::string out;  ///< what the command wrote to stdout (and stderr, when redirected there)
};

/// Runs `cmd` through the shell (give any redirection in it).
inline CommandResult run_command(const std::string& cmd) {
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef DQSD_BINARY
/// `dqsd ARGS`, stderr with stdout (or dropped, for output that must parse as JSON).
inline CommandResult run_dqsd(const std::string& args, bool with_stderr = true) {
  return run_command(std::string(DQSD_BINARY) + " " + args +
                     (with_stderr ? " 2>&1" : " 2>/dev/null"));
}
#endif

}  // namespace dqsd::testing
