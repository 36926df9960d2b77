// `dqsd figures`: the paper's Figures 1-6 and a comparison with the classic domains.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dqsd/io/figures.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/ship_file.hpp"

namespace dqsd::cli {
namespace {

struct FiguresOptions {
  std::string ship = ship::default_preset_name();
  std::string out = "dqsd-figures";
  bool force = false;
};

int run(const FiguresOptions& o) {
  const DqsdModel model{ShipSubmodel(io::load_ship(o.ship))};
  io::prepare_output_dir(o.out, o.force);
  for (const auto& stem : io::write_figures(model, o.out)) {
    std::cout << o.out << "/" << stem << ".png, " << o.out << "/" << stem << ".svg\n";
  }
  return kDone;
}

}  // namespace

Action add_figures_command(CLI::App& app) {
  auto o = std::make_shared<FiguresOptions>();
  CLI::App* cmd = app.add_subcommand(
      "figures", "Draw the paper's Figures 1-6 and a comparison with the classic domains");
  cmd->add_option("--ship", o->ship, "Preset name or ship file (YAML)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--force", o->force, "Write into an existing non-empty --out directory");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
