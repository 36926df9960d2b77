#pragma once
// The dqsd subcommands. Each registers its options on the app and returns the action to run.
#include <CLI/CLI.hpp>
#include <functional>

namespace dqsd::cli {

/// Exit codes of docs/design.md §4.
enum ExitCode : int { kDone = 0, kNoRoute = 1, kBadInput = 2, kInternalError = 3 };

/// Thrown by a command for a bad option value; main() prints it and exits with kBadInput.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Action = std::function<int()>;

Action add_domain_command(CLI::App& app);
Action add_inspect_command(CLI::App& app);
Action add_plan_command(CLI::App& app);
Action add_figures_command(CLI::App& app);
Action add_maneuver_command(CLI::App& app);
Action add_track_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_colregs_command(CLI::App& app);
Action add_ais_command(CLI::App& app);
Action add_simulate_command(CLI::App& app);
Action add_helm_command(CLI::App& app);

}  // namespace dqsd::cli
