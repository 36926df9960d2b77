// `dqsd helm` (issue #31): the recorded head-on stream with --fast, the files it will not
// overwrite unasked, its bad input, and a live run over loopback TCP ended by SIGTERM.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "dqsd/io/nmea.hpp"
#include "dqsd/io/route_rtz.hpp"
#include "run_command.hpp"
#include "test_tier.hpp"

namespace {

namespace fs = std::filesystem;
using dqsd::testing::run_dqsd;

const std::string kData = std::string(DQSD_TEST_DATA) + "/helm";
const std::string kScenario = kData + "/head-on.yaml";
const std::string kStream = kData + "/head-on.nmea";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dqsd-helm-cli-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// The lines of an NMEA output, each of which must end in CR LF.
std::vector<std::string> crlf_lines(const std::string& text) {
  std::vector<std::string> v;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find("\r\n", at);
    if (end == std::string::npos) {
      ADD_FAILURE() << "a line without CR LF: " << text.substr(at);
      break;
    }
    v.push_back(text.substr(at, end - at));
    at = end + 2;
  }
  return v;
}

TEST(CliHelm, RecordedHeadOnStreamWithFast) {
  const fs::path d = fresh_dir("fast");
  const std::string out = (d / "out.nmea").string(), rtz = (d / "route.rtz").string();
  const auto r = run_dqsd("helm " + kScenario + " --nmea-in " + kStream + " --nmea-out " + out +
                          " --fast --iterations 200 --rtz-out " + rtz);
  ASSERT_EQ(r.code, 0) << r.out;
  // The counts at exit: the recording's bad checksum, non-sentence and two unused sentences.
  EXPECT_NE(r.out.find("bad checksum 1, malformed 1, unknown 2"), std::string::npos) << r.out;
  const std::vector<std::string> lines = crlf_lines(read_file(out));
  ASSERT_GT(lines.size(), 9000u);
  int apb = 0, starboard = 0;
  for (const std::string& l : lines) {
    const auto p = dqsd::io::parse_nmea(l);
    ASSERT_EQ(p.status, dqsd::io::NmeaStatus::ok) << l;
    EXPECT_EQ(p.sentence.talker, "EC");
    if (p.sentence.formatter == "APB") {
      ++apb;
      const double hts = std::stod(p.sentence.fields[12]);
      if (hts >= 10.0 && hts <= 180.0) ++starboard;
    }
  }
  EXPECT_EQ(apb, 1801);  // one steering set per second of the recording
  EXPECT_GT(starboard, 0);
  // The last route, as ECDIS would read it.
  const auto wp = dqsd::io::read_route_rtz(rtz);
  EXPECT_GE(wp.size(), 2u);
  // The end status is the last line.
  EXPECT_NE(lines.back().find("TXT"), std::string::npos);
  fs::remove_all(d);
}

TEST(CliHelm, NeverOverwritesAFileUnasked) {
  const fs::path d = fresh_dir("files");
  const std::string out = (d / "out.nmea").string(), rtz = (d / "route.rtz").string();
  // The first two minutes of the recording are enough here.
  const std::string stream = (d / "short.nmea").string();
  {
    std::ifstream in(kStream);
    std::ofstream o(stream);
    std::string l;
    for (int n = 0; n < 300 && std::getline(in, l); ++n) o << l << "\n";
  }
  std::ofstream(out) << "a user's file\n";
  std::ofstream(rtz) << "a user's route\n";
  auto r = run_dqsd("helm " + kScenario + " --nmea-in " + stream + " --nmea-out " + out +
                    " --fast --iterations 50");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.out.find("--nmea-out = '" + out + "': the file exists (give --force to overwrite it)"),
      std::string::npos)
      << r.out;
  r = run_dqsd("helm " + kScenario + " --nmea-in " + stream + " --nmea-out " +
               (d / "new.nmea").string() + " --fast --iterations 50 --rtz-out " + rtz);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--rtz-out = '" + rtz + "': the file exists"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "new.nmea"));
  EXPECT_EQ(read_file(out), "a user's file\n");
  EXPECT_EQ(read_file(rtz), "a user's route\n");
  r = run_dqsd("helm " + kScenario + " --nmea-in " + stream + " --nmea-out " + out +
               " --fast --iterations 50 --rtz-out " + rtz + " --force");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(read_file(rtz).find("<route"), std::string::npos);
  fs::remove_all(d);
}

TEST(CliHelm, BadInputNamesTheOptionAndValue) {
  const fs::path d = fresh_dir("bad");
  const std::string out = " --nmea-out " + (d / "o.nmea").string();
  const auto expect = [&](const std::string& args, const std::string& message) {
    const auto r = run_dqsd("helm " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  };
  expect(kScenario + " --nmea-in serial:///dev/ttyS0" + out,
         "--nmea-in = 'serial:///dev/ttyS0': unknown scheme 'serial'");
  expect(kScenario + " --nmea-in " + kStream + " --nmea-out tcp://localhost",
         "--nmea-out = 'tcp://localhost': expected HOST:PORT");
  expect(kScenario + " --nmea-in tcp://127.0.0.1:10110 --fast" + out,
         "--fast needs a file for --nmea-in (got 'tcp://127.0.0.1:10110')");
  expect(kScenario + " --nmea-in " + (d / "none.nmea").string() + out,
         "--nmea-in = '" + (d / "none.nmea").string() + "': cannot open");
  expect(kScenario + " --nmea-in " + kStream + out + " --replan-s -5", "--replan-s = -5");
  expect(kScenario + " --nmea-in " + kStream + out + " --talker gps", "--talker = 'gps'");
  expect(kScenario + " --nmea-in " + kStream + out + " --ais-range-nm 0", "--ais-range-nm = 0");
  expect(kScenario + " --nmea-in " + kStream + out + " --rudder 5", "--rudder");
  expect(kScenario + " --nmea-out x.nmea", "--nmea-in is required");
  std::ofstream(d / "bad.yaml") << "name: bad\nown_ship: {preset: esso-osaka, start: {lat: 1.2, "
                                   "lon: 103.8, heading_deg: 0, speed_kn: 12}}\ngoal: {lat: 1.3, "
                                   "lon: 103.8, radius_m: -600}\n";
  expect((d / "bad.yaml").string() + " --nmea-in " + kStream + out, "radius_m");
  EXPECT_FALSE(fs::exists(d / "o.nmea"));
  // The simulator's side of the loop.
  const std::string ship = "simulate " + kData + "/loop-ship.yaml";
  const auto expect_sim = [&](const std::string& args, const std::string& message) {
    const auto r = run_dqsd(ship + " " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  };
  expect_sim("--nmea-in tcp://127.0.0.1:10111",
             "--nmea-in and --nmea-out go together (the helm's output and input)");
  expect_sim("--nmea-in tcp://127.0.0.1:10111 --nmea-out tcp://127.0.0.1:10110 --speed 0",
             "--speed = 0");
  expect_sim("--nmea-in tcp://127.0.0.1:10111 --nmea-out tcp://127.0.0.1:10110 --replan-s 30",
             "with --nmea-in the helm at the other end plans");
  expect_sim("--nmea-in tcp://127.0.0.1:10111 --nmea-out ftp://host:21",
             "--nmea-out = 'ftp://host:21': unknown scheme 'ftp'");
  expect_sim("--nmea-in tcp://127.0.0.1:10111 --nmea-out tcp://127.0.0.1:10110 --start yesterday",
             "--start = 'yesterday': expected ISO 8601");
  expect(kScenario + " --nmea-in " + kStream + out + " --clock sundial", "--clock = 'sundial'");
  fs::remove_all(d);
}

/// A loopback port nobody listens on now.
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

TEST(CliHelm, LiveOverLoopbackTcpEndsCleanlyOnSigterm) {
  const fs::path d = fresh_dir("tcp");
  const std::string out = (d / "out.nmea").string(), err = (d / "err.txt").string();
  const int port = free_port();
  const std::string in_uri = "tcp-listen://127.0.0.1:" + std::to_string(port);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::execl(DQSD_BINARY, "dqsd", "helm", kScenario.c_str(), "--nmea-in", in_uri.c_str(),
            "--nmea-out", out.c_str(), "--iterations", "200", "--status-s", "0",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Connect (the helm binds after reading the scenario), then send fixes of now, one a second:
  // the waits only bound the test, nothing is timed.
  int s = -1;
  for (int i = 0; i < 300 && s < 0; ++i) {
    s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(s);
      s = -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ASSERT_GE(s, 0) << read_file(err);
  bool steering = false;
  for (int i = 0; i < 120 && !steering; ++i) {
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const std::string lines = dqsd::io::format_rmc("GP", std::floor(now), true,
                                                   1.2 + i * 6.17 / 111000.0, 103.8, 12.0, 0.0) +
                              "\r\n" + dqsd::io::format_hdt("HE", 0.0) + "\r\n";
    ASSERT_EQ(::send(s, lines.data(), lines.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(lines.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    steering = read_file(out).find("APB") != std::string::npos;
  }
  ::close(s);
  EXPECT_TRUE(steering) << read_file(err);
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(err);
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(err);
  const std::string e = read_file(err);
  EXPECT_NE(e.find("dqsd helm: lines"), std::string::npos) << e;
  EXPECT_NE(e.find("1 connections"), std::string::npos) << e;
  // Flushed: the end status TXT is the last line written.
  const std::vector<std::string> lines = crlf_lines(read_file(out));
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("TXT"), std::string::npos) << lines.back();
  for (const std::string& l : lines)
    EXPECT_EQ(dqsd::io::parse_nmea(l).status, dqsd::io::NmeaStatus::ok) << l;
  fs::remove_all(d);
}

}  // namespace

namespace {

/// Starts `dqsd ARGS...` with stdout and stderr to files; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(o, 1);
  ::dup2(e, 2);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>("dqsd"));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(DQSD_BINARY, argv.data());
  ::_exit(127);
}

// Issue #31 item 3: the whole loop over loopback sockets. `dqsd helm` serves on two ports and runs
// on the stream's clock; `dqsd simulate --nmea-in --nmea-out` connects to both and sails the
// passage at 40 times real time (38 simulated minutes, about a minute of wall time), the tanker
// head-on heard only by AIS.
TEST(CliHelm, TheWholeLoopOverLoopbackSockets) {
  // Issue #31 item 3: a 30-minute passage (6 nm at 12 kn) paced at 20x real time, about
  // 100 s of wall time. Under the sanitizers the helm's plans lag the ship by whole legs
  // (HelmLoop.HeadOnPassageSteeredOverNmea runs the same loop there, unpaced, in one process).
  DQSD_SKIP_IN_FAST_TIER("paced at 20x real time");
  const fs::path d = fresh_dir("loop");
  const int to_helm = free_port(), from_helm = free_port();
  const std::string a = "127.0.0.1:" + std::to_string(to_helm),
                    b = "127.0.0.1:" + std::to_string(from_helm);
  const pid_t helm =
      spawn({"helm", kData + "/loop-helm.yaml", "--nmea-in", "tcp-listen://" + a, "--nmea-out",
             "tcp-listen://" + b, "--clock", "stream", "--iterations", "200", "--status-s", "0"},
            (d / "helm.out").string(), (d / "helm.err").string());
  ASSERT_GT(helm, 0);
  // The simulator connects with back-off until the helm listens; nothing here is timed.
  const pid_t ship = spawn({"simulate", kData + "/loop-ship.yaml", "--nmea-in", "tcp://" + b,
                            "--nmea-out", "tcp://" + a, "--speed", "20", "--json"},
                           (d / "ship.json").string(), (d / "ship.err").string());
  ASSERT_GT(ship, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(ship, &status, 0), ship);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(d / "ship.err");
  ::kill(helm, SIGTERM);
  int helm_status = 0;
  ASSERT_EQ(::waitpid(helm, &helm_status, 0), helm);
  EXPECT_TRUE(WIFEXITED(helm_status) && WEXITSTATUS(helm_status) == 0) << read_file(d / "helm.err");
  const std::string json = read_file(d / "ship.json");
  // The floors: the goal reached, no contact, the least distance at least 0.5 nm, the
  // cross-track error reported (and kept within a few cables), every line good.
  EXPECT_NE(json.find("\"status\": \"reached_goal\""), std::string::npos) << json;
  const auto number = [&](const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
  };
  EXPECT_GE(number("least_distance_nm"), 0.5) << json;
  EXPECT_GT(number("xte_reports"), 1000.0) << json;
  EXPECT_LT(number("xte_rms_m"), 0.2 * 1852.0) << json;
  EXPECT_EQ(number("bad_lines_in"), 0.0) << json;
  EXPECT_GT(number("apb_steered"), 1000.0) << json;
  const std::string he = read_file(d / "helm.err");
  EXPECT_NE(he.find("bad checksum 0, malformed 0, unknown 0"), std::string::npos) << he;
  EXPECT_EQ(he.find("(risk 0"), std::string::npos) << he;  // the tanker heard is a new risk
  EXPECT_NE(he.find("(risk "), std::string::npos) << he;
  fs::remove_all(d);
}

}  // namespace
