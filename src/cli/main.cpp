// dqsd: the command-line front of the library. The only code that catches exceptions.
#include <iostream>

#include "commands.hpp"
#include "dqsd/io/input_error.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace dqsd::cli;
  CLI::App app{"dqsd: ship route planning with Dynamic Quaternion Ship Domains", "dqsd"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dqsd 0.1.0");
  const Action domain = add_domain_command(app);
  const Action inspect = add_inspect_command(app);
  const Action plan = add_plan_command(app);
  const Action figures = add_figures_command(app);
  const Action maneuver = add_maneuver_command(app);
  const Action track = add_track_command(app);
  const Action bench = add_bench_command(app);
  const Action colregs = add_colregs_command(app);
  const Action ais = add_ais_command(app);
  const Action simulate = add_simulate_command(app);
  const Action helm = add_helm_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    if (app.got_subcommand("domain")) return domain();
    if (app.got_subcommand("inspect")) return inspect();
    if (app.got_subcommand("plan")) return plan();
    if (app.got_subcommand("figures")) return figures();
    if (app.got_subcommand("maneuver")) return maneuver();
    if (app.got_subcommand("track")) return track();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("colregs")) return colregs();
    if (app.got_subcommand("ais")) return ais();
    if (app.got_subcommand("simulate")) return simulate();
    if (app.got_subcommand("helm")) return helm();
    return kInternalError;
  } catch (const UsageError& e) {
    std::cerr << "dqsd: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const dqsd::io::InputError& e) {
    std::cerr << "dqsd: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "dqsd: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "dqsd: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}

}  // namespace

// Anything thrown while the command line is set up (before run's own handlers) is an internal
// error, reported as one: no exception leaves main.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "dqsd: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "dqsd: internal error\n";
  }
  return dqsd::cli::kInternalError;
}
