// `dqsd domain`: the DQSD of one ship at one instant (paper eq. 6).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "dqsd/core/dqsd.hpp"
#include "dqsd/io/ship_file.hpp"
#include "dqsd/units.hpp"

namespace dqsd::cli {
namespace {

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;

struct DomainOptions {
  std::string ship = ship::default_preset_name();
  double speed_kn = 0.0;
  double rudder_deg = 0.0;
  std::vector<double> human{0.0, 0.0, 0.0};
  std::vector<double> env{1.0, 0.0, 0.0, 0.0};
  double alpha = 0.75;
  bool json = false;
};

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check(bool ok, const std::string& option, double value, const std::string& rule) {
  if (!ok) throw UsageError(option + " = " + fmt(value) + ": " + rule);
}

int run(const DomainOptions& o) {
  check(std::isfinite(o.speed_kn) && o.speed_kn > 0.0 && o.speed_kn <= 50.0, "--speed-kn",
        o.speed_kn, "must be a speed in (0, 50] kn");
  const char* human_names[] = {"skill", "physical", "mental"};
  for (std::size_t i = 0; i < 3; ++i) {
    check(std::isfinite(o.human[i]) && o.human[i] >= -1.0 && o.human[i] <= 0.0,
          std::string("--human ") + human_names[i], o.human[i], "must be in [-1, 0]");
  }
  const char* env_names[] = {"visibility", "wind", "wave", "congestion"};
  for (std::size_t i = 0; i < 4; ++i) {
    check(std::isfinite(o.env[i]) && o.env[i] >= 0.0 && o.env[i] <= 1.0,
          std::string("--env ") + env_names[i], o.env[i], "must be in [0, 1]");
  }
  check(std::isfinite(o.alpha) && o.alpha > 0.0 && o.alpha <= 1.0, "--alpha", o.alpha,
        "must be in (0, 1]");

  ship::Ship ship = io::load_ship(o.ship);
  const double max_deg = ship.particulars.rudder.max_rad / kDeg;
  check(std::isfinite(o.rudder_deg) && std::abs(o.rudder_deg) <= max_deg + 1e-9, "--rudder-deg",
        o.rudder_deg, "must be within the rudder limit of +-" + fmt(max_deg) + " deg");
  ShipSubmodelOptions sub;
  sub.alpha = o.alpha;
  const DqsdModel model{ShipSubmodel(ship, sub)};
  DqsdInputs in;
  in.speed_mps = o.speed_kn * kKnot;
  in.rudder_order_rad = o.rudder_deg * kDeg;
  in.navigator = {o.human[0], o.human[1], o.human[2]};
  in.conditions = {o.env[0], o.env[1], o.env[2], o.env[3]};
  const DqsdParameters p = model.evaluate(in);
  const ShipSubmodelOutput& s = p.ship;

  if (o.json) {
    nlohmann::ordered_json j;
    j["R_fore_m"] = s.Q.fore_m;
    j["R_aft_m"] = s.Q.aft_m;
    j["R_starb_m"] = s.Q.starb_m;
    j["R_port_m"] = s.Q.port_m;
    j["C"] = p.C;
    j["k"] = p.k;
    j["K_per_s"] = s.nomoto.K_per_s;
    j["T1_s"] = s.nomoto.T1_s;
    j["T2_s"] = s.nomoto.T2_s;
    j["T3_s"] = s.nomoto.T3_s;
    j["course_stable"] = s.nomoto.course_stable();
    j["advance_m"] = s.advance_m;
    j["turning_diameter_m"] = s.turning_diameter_m;
    j["t1_s"] = s.t1_s;
    j["method"] = to_string(s.method);
    std::cout << j.dump(2) << "\n";
    return kDone;
  }
  const domain::Radii r = p.radii();
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "DQSD of '" << ship.particulars.name << "' (L " << ship.particulars.length_m
            << " m) at " << o.speed_kn << " kn, rudder " << o.rudder_deg << " deg\n";
  std::cout << "  ship submodel Q (eq. 15)   fore " << s.Q.fore_m << "  aft " << s.Q.aft_m
            << "  starb " << s.Q.starb_m << "  port " << s.Q.port_m << " m\n";
  std::cout << std::setprecision(4);
  std::cout << "  zoom C (eq. 24)            " << p.C << "\n";
  std::cout << "  shape k (eq. 21)           " << p.k << "\n";
  std::cout << std::setprecision(1);
  std::cout << "  domain C*Q (eq. 6)         fore " << r.fore_m << "  aft " << r.aft_m << "  starb "
            << r.starb_m << "  port " << r.port_m << " m\n";
  std::cout << "  advance A_d " << s.advance_m << " m, turning diameter D " << s.turning_diameter_m
            << " m, t1 " << s.t1_s << " s (" << to_string(s.method) << ")\n";
  std::cout << std::setprecision(5) << "  Nomoto (eq. 10)            K " << s.nomoto.K_per_s
            << " 1/s, T1 " << s.nomoto.T1_s << " s, T2 " << s.nomoto.T2_s << " s, T3 "
            << s.nomoto.T3_s << " s, "
            << (s.nomoto.course_stable() ? "course-stable" : "course-unstable") << "\n";
  for (const auto& e : ship.estimated) std::cout << "  estimated: " << e << "\n";
  return kDone;
}

}  // namespace

Action add_domain_command(CLI::App& app) {
  auto o = std::make_shared<DomainOptions>();
  CLI::App* cmd = app.add_subcommand("domain", "The DQSD of one ship at one instant (eq. 6)");
  cmd->add_option("--ship", o->ship, "Preset name or ship file (YAML)")->capture_default_str();
  cmd->add_option("--speed-kn", o->speed_kn, "Ship speed V in knots")->required();
  cmd->add_option("--rudder-deg", o->rudder_deg,
                  "Rudder order delta0 in degrees (+ starboard); |delta0| < 5 uses 5 (Sec. 3.1)")
      ->required();
  cmd->add_option("--human", o->human, "Navigator state skill,physical,mental, each in [-1, 0]")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  cmd->add_option("--env", o->env, "Circumstances visibility,wind,wave,congestion, each in [0, 1]")
      ->delimiter(',')
      ->expected(4)
      ->capture_default_str();
  cmd->add_option("--alpha", o->alpha, "COLREGs factor alpha of eq. (15), in (0, 1]")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object instead of a table");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
