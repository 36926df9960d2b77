// The Python module `dqsd` (issue #17): scenarios from files or dicts, planning and replanning,
// the final (smoothed) route, the DQSD at one instant, and the route-quality and COLREGs figures.
// An adapter like the CLI: pybind11 types stay in this file. Tracks leave as NumPy arrays, units
// as in the library (SI, world frame x north, y east, angles in rad) unless a name says otherwise.
// The planner releases the GIL while it plans, so Python threads may run meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dqsd/bench/bench.hpp"
#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/core/dqsd.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/io/ship_file.hpp"
#include "dqsd/io/traffic_situation.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/sim/simulate.hpp"
#include "dqsd/smooth/final_route.hpp"
#include "dqsd/units.hpp"

namespace py = pybind11;
using namespace dqsd;

namespace {

/// The columns of a track array, in order.
constexpr const char* kTrackColumns[] = {
    "t_s",   "x_m",     "y_m",       "psi_rad",          "u_mps",
    "v_mps", "r_radps", "delta_rad", "rudder_order_rad", "speed_order_mps"};
constexpr py::ssize_t kTrackWidth = 10;

/// A trajectory as an (N, 10) float array (columns kTrackColumns; speed_order_mps NaN where the
/// route gives none: the service speed).
py::array_t<double> track_array(const plan::Trajectory& t) {
  py::array_t<double> a({static_cast<py::ssize_t>(t.size()), kTrackWidth});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const motion::ShipState& s = t[i].state;
    const double row[kTrackWidth] = {s.t_s,
                                     s.x_W_m,
                                     s.y_W_m,
                                     s.psi_rad,
                                     s.u_mps,
                                     s.v_mps,
                                     s.r_radps,
                                     s.delta_rad,
                                     t[i].rudder_order_rad,
                                     t[i].speed_order_mps.value_or(std::nan(""))};
    for (py::ssize_t j = 0; j < kTrackWidth; ++j) m(static_cast<py::ssize_t>(i), j) = row[j];
  }
  return a;
}

py::array_t<double> points_array(const std::vector<Eigen::Vector2d>& p) {
  py::array_t<double> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = p[i].x();
    m(static_cast<py::ssize_t>(i), 1) = p[i].y();
  }
  return a;
}

py::tuple xy(const Eigen::Vector2d& p) {
  return py::make_tuple(p.x(), p.y());
}

/// The scenario's options checked as the file reader checks them (ValueError naming every key).
smooth::Problem checked(smooth::Problem sc) {
  const std::vector<world::OptionProblem> problems = smooth::scenario_problems(sc);
  if (!problems.empty()) throw std::invalid_argument(world::problems_text(sc, problems));
  return sc;
}

/// Python's Planner: the planner and the smoothing options of the scenario it was given, so that
/// its `scenario` is the whole scenario (smooth::Problem), as Python knows it.
struct PyPlanner {
  explicit PyPlanner(const smooth::Problem& s) : planner(s), smoothing(s.smoothing) {}
  /// On the chart geometry of `same_chart` (plan::Planner's sharing constructor).
  PyPlanner(const smooth::Problem& s, const PyPlanner& same_chart)
      : planner(s, same_chart.planner), smoothing(s.smoothing) {}
  plan::Planner planner;
  smooth::SmoothingOptions smoothing;
  /// Set while the planner plans (the GIL released) or is read by another's construction: a
  /// plan::Planner is not thread-safe itself, so a second use meanwhile is refused.
  mutable std::atomic<bool> busy{false};
};

/// Holds a PyPlanner's busy flag for one call; already held: RuntimeError.
class BusyGuard {
 public:
  explicit BusyGuard(const PyPlanner& p) : flag_(p.busy) {
    if (flag_.exchange(true))
      throw std::runtime_error(
          "this Planner is planning in another thread: a Planner plans one call at a time, and "
          "a sharing Planner is constructed while its same_chart is not planning");
  }
  ~BusyGuard() { flag_ = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::atomic<bool>& flag_;
};

/// A scenario from a dict with the YAML file's keys: written as JSON, which is YAML, and read by
/// the same reader (the same checks and messages; the map and ship files relative to base_dir).
smooth::Problem scenario_from_dict(const py::dict& d, const std::string& base_dir) {
  const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
  return io::read_scenario_text(text, "<dict>", base_dir);
}

py::dict domain_at(double speed_kn, double rudder_deg, const std::vector<double>& human,
                   const std::vector<double>& env, const std::string& ship_name, double alpha) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw py::value_error(what);
  };
  require(std::isfinite(speed_kn) && speed_kn > 0.0 && speed_kn <= 50.0,
          "speed_kn must be in (0, 50] kn");
  require(human.size() == 3, "human must be (skill, physical, mental)");
  require(env.size() == 4, "env must be (visibility, wind, wave, congestion)");
  for (double h : human)
    require(std::isfinite(h) && h >= -1.0 && h <= 0.0, "human values must be in [-1, 0]");
  for (double e : env)
    require(std::isfinite(e) && e >= 0.0 && e <= 1.0, "env values must be in [0, 1]");
  require(std::isfinite(alpha) && alpha > 0.0 && alpha <= 1.0, "alpha must be in (0, 1]");
  const ship::Ship ship = io::load_ship(ship_name);
  const double max_deg = units::to_deg(ship.particulars.rudder.max_rad);
  require(std::isfinite(rudder_deg) && std::abs(rudder_deg) <= max_deg + 1e-9,
          "rudder_deg must be within the rudder limit of +-" + std::to_string(max_deg) + " deg");
  ShipSubmodelOptions sub;
  sub.alpha = alpha;
  const DqsdModel model{ShipSubmodel(ship, sub)};
  DqsdInputs in;
  in.speed_mps = speed_kn * units::kKnot_mps;
  in.rudder_order_rad = units::deg(rudder_deg);
  in.navigator = {human[0], human[1], human[2]};
  in.conditions = {env[0], env[1], env[2], env[3]};
  const DqsdParameters p = model.evaluate(in);
  const domain::Radii q = p.ship.Q, r = p.radii();
  py::dict out;
  out["length_m"] = ship.particulars.length_m;
  out["beam_m"] = ship.particulars.beam_m;
  out["Q_fore_m"] = q.fore_m;  // eq. (15)
  out["Q_aft_m"] = q.aft_m;
  out["Q_starb_m"] = q.starb_m;
  out["Q_port_m"] = q.port_m;
  out["C"] = p.C;              // eq. (24)
  out["k"] = p.k;              // eq. (21)
  out["R_fore_m"] = r.fore_m;  // C·Q, eq. (6)
  out["R_aft_m"] = r.aft_m;
  out["R_starb_m"] = r.starb_m;
  out["R_port_m"] = r.port_m;
  out["K_per_s"] = p.ship.nomoto.K_per_s;  // eq. (10)
  out["T1_s"] = p.ship.nomoto.T1_s;
  out["T2_s"] = p.ship.nomoto.T2_s;
  out["T3_s"] = p.ship.nomoto.T3_s;
  out["course_stable"] = p.ship.nomoto.course_stable();
  out["advance_m"] = p.ship.advance_m;
  out["turning_diameter_m"] = p.ship.turning_diameter_m;
  out["method"] = to_string(p.ship.method);
  return out;
}

void bind_scenario(py::module_& m) {
  py::class_<plan::PlannerOptions>(m, "PlannerOptions",
                                   "The scenario's `planner:` section (SI units)")
      .def_readwrite("name", &plan::PlannerOptions::name)
      .def_readwrite("time_s", &plan::PlannerOptions::time_s)
      .def_readwrite("seed", &plan::PlannerOptions::seed)
      .def_readwrite("iterations", &plan::PlannerOptions::iterations)
      .def_readwrite("w_time", &plan::PlannerOptions::w_time)
      .def_readwrite("w_domain", &plan::PlannerOptions::w_domain)
      .def_readwrite("w_rudder", &plan::PlannerOptions::w_rudder)
      .def_readwrite("guide", &plan::PlannerOptions::guide)
      .def_readwrite("speed_orders", &plan::PlannerOptions::speed_orders)
      .def_readwrite("stop_at_first_solution", &plan::PlannerOptions::stop_at_first_solution);
  py::class_<smooth::SmoothingOptions>(m, "SmoothingOptions", "The scenario's `smoothing:` section")
      .def_readwrite("enabled", &smooth::SmoothingOptions::enabled)
      .def_readwrite("time_s", &smooth::SmoothingOptions::time_s)
      .def_readwrite("max_iterations", &smooth::SmoothingOptions::max_iterations)
      .def_readwrite("rounds", &smooth::SmoothingOptions::rounds);

  py::class_<world::TargetShip>(m, "Target", "A target ship on a constant course (world frame, SI)")
      .def(py::init([](std::string id, double x_m, double y_m, double course_rad, double speed_mps,
                       double length_m, double beam_m) {
             world::TargetShip t;
             t.id = std::move(id);
             t.start_W = {x_m, y_m};
             t.course_rad = course_rad;
             t.speed_mps = speed_mps;
             t.length_m = length_m;
             t.beam_m = beam_m;
             if (!(std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(course_rad)) ||
                 !(speed_mps >= 0.0 && speed_mps < 30.0) || !(length_m > 0.0 && beam_m > 0.0) ||
                 !std::isfinite(length_m) || !std::isfinite(beam_m)) {
               throw py::value_error("Target '" + t.id +
                                     "': finite position and course, speed in [0, 30) m/s, "
                                     "positive length and beam are needed");
             }
             return t;
           }),
           py::arg("id"), py::arg("x_m"), py::arg("y_m"), py::arg("course_rad"),
           py::arg("speed_mps"), py::arg("length_m"), py::arg("beam_m"))
      .def_readonly("id", &world::TargetShip::id)
      .def_property_readonly("position", [](const world::TargetShip& t) { return xy(t.start_W); })
      .def_readonly("course_rad", &world::TargetShip::course_rad)
      .def_readonly("speed_mps", &world::TargetShip::speed_mps)
      .def_readonly("length_m", &world::TargetShip::length_m)
      .def_readonly("beam_m", &world::TargetShip::beam_m)
      .def(
          "at",
          [](const world::TargetShip& t, double t_s) {
            const world::TargetPose p = t.at(t_s);
            return py::make_tuple(p.p_W.x(), p.p_W.y(), p.psi_rad);
          },
          py::arg("t_s"), "(x_m, y_m, course_rad) at time t_s");

  py::class_<smooth::Problem>(m, "Scenario",
                              "A planning problem, as read from a scenario file (smooth::Problem)")
      .def_readonly("name", &smooth::Problem::name)
      .def_readonly("source", &smooth::Problem::source)
      .def_property_readonly("start", [](const smooth::Problem& s) { return xy(s.own.start_W); })
      .def_property_readonly("heading_rad",
                             [](const smooth::Problem& s) { return s.own.heading_rad; })
      .def_property_readonly("speed_mps", [](const smooth::Problem& s) { return s.own.speed_mps; })
      .def_property_readonly("goal", [](const smooth::Problem& s) { return xy(s.goal.p_W); })
      .def_property_readonly("goal_radius_m",
                             [](const smooth::Problem& s) { return s.goal.radius_m; })
      .def_property_readonly(
          "ship_length_m", [](const smooth::Problem& s) { return s.own.ship.particulars.length_m; })
      .def_property_readonly("ship_beam_m",
                             [](const smooth::Problem& s) { return s.own.ship.particulars.beam_m; })
      .def_readwrite("targets", &smooth::Problem::targets)
      .def_readwrite("planner", &smooth::Problem::planner)
      .def_readwrite("smoothing", &smooth::Problem::smoothing)
      .def("copy", [](const smooth::Problem& s) { return smooth::Problem(s); })
      .def("__repr__", [](const smooth::Problem& s) {
        return "<dqsd.Scenario '" + s.name + "' with " + std::to_string(s.targets.size()) +
               " targets>";
      });

  m.def(
      "read_scenario", [](const std::string& path) { return io::read_scenario(path); },
      py::arg("path"),
      "Reads a scenario file: YAML, or a DNV maritime-schema traffic situation (.json); bad input "
      "raises ValueError naming the file, line (YAML) or JSON pointer, key and value");
  m.def(
      "read_traffic_situation",
      [](const std::string& path) {
        io::TrafficSituation s = io::read_traffic_situation(path);
        return py::make_tuple(std::move(s.problem), s.notes);
      },
      py::arg("path"),
      "Reads a DNV maritime-schema 0.2.0 traffic situation (JSON): (Scenario, notes), the notes "
      "saying what the reader assumed (the own ship's preset, the goal radius, keys not used)");
  m.def("scenario_from_dict", &scenario_from_dict, py::arg("scenario"), py::arg("base_dir") = ".",
        "A scenario from a dict with the scenario file's keys; map and ship files relative to "
        "base_dir");
}

void bind_state(py::module_& m) {
  py::class_<motion::ShipState>(m, "ShipState",
                                "The own ship's state (world frame: x north, y east, SI)")
      .def(py::init([](double t_s, double x_m, double y_m, double psi_rad, double u_mps,
                       double v_mps, double r_radps, double delta_rad) {
             return motion::ShipState{t_s, x_m, y_m, psi_rad, u_mps, v_mps, r_radps, delta_rad};
           }),
           py::arg("t_s"), py::arg("x_m"), py::arg("y_m"), py::arg("psi_rad"), py::arg("u_mps"),
           py::arg("v_mps") = 0.0, py::arg("r_radps") = 0.0, py::arg("delta_rad") = 0.0)
      .def_readwrite("t_s", &motion::ShipState::t_s)
      .def_readwrite("x_m", &motion::ShipState::x_W_m)
      .def_readwrite("y_m", &motion::ShipState::y_W_m)
      .def_readwrite("psi_rad", &motion::ShipState::psi_rad)
      .def_readwrite("u_mps", &motion::ShipState::u_mps)
      .def_readwrite("v_mps", &motion::ShipState::v_mps)
      .def_readwrite("r_radps", &motion::ShipState::r_radps)
      .def_readwrite("delta_rad", &motion::ShipState::delta_rad);
}

void bind_results(py::module_& m) {
  py::class_<plan::RouteQuality>(
      m, "RouteQuality", "How a navigator would judge the route's shape (docs/design.md §9)")
      .def_readonly("length_m", &plan::RouteQuality::length_m)
      .def_readonly("length_ratio", &plan::RouteQuality::length_ratio)
      .def_readonly("course_reversals", &plan::RouteQuality::course_reversals)
      .def_readonly("self_intersections", &plan::RouteQuality::self_intersections)
      .def_readonly("legs", &plan::RouteQuality::legs)
      .def_readonly("straight_fraction", &plan::RouteQuality::straight_fraction)
      .def_readonly("total_turn_deg", &plan::RouteQuality::total_turn_deg);

  py::class_<colregs::TargetEvaluation>(m, "TargetEvaluation",
                                        "One target's COLREGs judgement on the route")
      .def_readonly("target", &colregs::TargetEvaluation::target)
      .def_property_readonly(
          "situation",
          [](const colregs::TargetEvaluation& e) { return to_string(e.encounter.situation); })
      .def_readonly("rules", &colregs::TargetEvaluation::rules)
      .def_readonly("dcpa_m", &colregs::TargetEvaluation::dcpa_m)
      .def_readonly("tcpa_s", &colregs::TargetEvaluation::tcpa_s)
      .def_property_readonly(
          "verdict", [](const colregs::TargetEvaluation& e) { return to_string(e.verdict); })
      .def_property_readonly("reasons",
                             [](const colregs::TargetEvaluation& e) {
                               std::vector<std::pair<std::string, std::string>> r;
                               for (const colregs::Check& c : e.reasons)
                                 r.emplace_back(c.check, c.detail);
                               return r;
                             })
      .def_readonly("notes", &colregs::TargetEvaluation::notes);
  py::class_<colregs::Evaluation>(m, "ColregsEvaluation",
                                  "The route's COLREGs evaluation (colregs/evaluation.hpp)")
      .def_readonly("targets", &colregs::Evaluation::targets)
      .def_readonly("compliance", &colregs::Evaluation::compliance)
      .def_readonly("least_dcpa_m", &colregs::Evaluation::least_dcpa_m)
      .def_readonly("violations", &colregs::Evaluation::violations);

  py::class_<plan::PlanResult>(m, "PlanResult", "What the planner found (plan/planner.hpp)")
      .def_property_readonly("status",
                             [](const plan::PlanResult& r) { return to_string(r.status); })
      .def_property_readonly("has_route", &plan::PlanResult::has_route)
      .def_readonly("planner", &plan::PlanResult::planner)
      .def_readonly("seed", &plan::PlanResult::seed)
      .def_readonly("planning_time_s", &plan::PlanResult::planning_time_s)
      .def_readonly("first_solution_time_s", &plan::PlanResult::first_solution_time_s)
      .def_readonly("planner_cost", &plan::PlanResult::planner_cost)
      .def_readonly("cost", &plan::PlanResult::cost)
      .def_readonly("duration_s", &plan::PlanResult::duration_s)
      .def_readonly("length_m", &plan::PlanResult::length_m)
      .def_readonly("min_clearance_m", &plan::PlanResult::min_clearance_m)
      .def_readonly("max_intrusion_degree", &plan::PlanResult::max_intrusion_degree)
      .def_readonly("goal_distance_m", &plan::PlanResult::goal_distance_m)
      .def_readonly("shortcuts", &plan::PlanResult::shortcuts)
      .def_readonly("quality", &plan::PlanResult::quality)
      .def_readonly("colregs", &plan::PlanResult::colregs)
      .def_readonly("diagnostics", &plan::PlanResult::diagnostics)
      .def_property_readonly(
          "track", [](const plan::PlanResult& r) { return track_array(r.trajectory); },
          "(N, 10) array, columns dqsd.TRACK_COLUMNS")
      .def_property_readonly(
          "waypoints", [](const plan::PlanResult& r) { return points_array(r.waypoints_W); },
          "(M, 2) array of the turning points (x_m, y_m); empty for rudder control")
      .def(
          "brief_report", [](const plan::PlanResult& r) { return plan::brief_report(r); },
          "A few lines: status, length, duration, clearance, COLREGs, time (plan::brief_report)")
      .def("__str__", [](const plan::PlanResult& r) { return plan::brief_report(r); });

  py::class_<smooth::FinalRoute>(m, "FinalRoute", "Planned, smoothed, and the route to sail picked")
      .def_readonly("plan", &smooth::FinalRoute::plan)
      .def_property_readonly("has_route", &smooth::FinalRoute::has_route)
      .def_property_readonly("smoothed", &smooth::FinalRoute::smoothed)
      .def_property_readonly(
          "smoothing_status",
          [](const smooth::FinalRoute& f) { return to_string(f.smoothing.status); })
      .def_property_readonly("cost", &smooth::FinalRoute::cost)
      .def_property_readonly("min_clearance_m", &smooth::FinalRoute::min_clearance_m)
      .def_property_readonly("max_intrusion_degree", &smooth::FinalRoute::max_intrusion_degree)
      .def_property_readonly(
          "track", [](const smooth::FinalRoute& f) { return track_array(f.route()); },
          "(N, 10) array of the route to sail, columns dqsd.TRACK_COLUMNS")
      .def(
          "brief_report", [](const smooth::FinalRoute& f) { return smooth::brief_report(f); },
          "What `dqsd plan` prints of the route to sail (smooth::brief_report)")
      .def("__str__", [](const smooth::FinalRoute& f) { return smooth::brief_report(f); });
}

void bind_planning(py::module_& m) {
  py::class_<PyPlanner>(m, "Planner",
                        "One planning problem and its state between calls (plan/planner.hpp)")
      .def(py::init(
               [](const smooth::Problem& s) { return std::make_unique<PyPlanner>(checked(s)); }),
           py::arg("scenario"))
      .def(py::init([](const std::string& path) {
             return std::make_unique<PyPlanner>(io::read_scenario(path));
           }),
           py::arg("path"))
      .def(py::init([](const smooth::Problem& s, const PyPlanner& same_chart) {
             const smooth::Problem sc = checked(s);
             const BusyGuard guard(same_chart);
             return std::make_unique<PyPlanner>(sc, same_chart);
           }),
           py::arg("scenario"), py::arg("same_chart"),
           "A planner on the chart geometry of same_chart (built once, shared; the same map and "
           "own ship, else ValueError; its own traffic, conditions, goal and options)")
      .def(py::init([](const std::string& path, const PyPlanner& same_chart) {
             const smooth::Problem sc = io::read_scenario(path);
             const BusyGuard guard(same_chart);
             return std::make_unique<PyPlanner>(sc, same_chart);
           }),
           py::arg("path"), py::arg("same_chart"))
      .def(
          "shares_chart_with",
          [](const PyPlanner& p, const PyPlanner& other) {
            const BusyGuard a(p);
            if (&p == &other) return true;
            const BusyGuard b(other);
            return p.planner.shares_chart_with(other.planner);
          },
          py::arg("other"), "Whether the two plan on one chart geometry (built once)")
      .def(
          "plan",
          [](PyPlanner& p, double deadline_s) {
            const BusyGuard guard(p);
            return p.planner.plan(deadline_s);
          },
          py::arg("deadline_s"), py::call_guard<py::gil_scoped_release>(),
          "Plans from the scenario's start within deadline_s of wall-clock time (anytime)")
      .def(
          "replan",
          [](PyPlanner& p, const motion::ShipState& own, std::vector<world::TargetShip> traffic,
             double deadline_s) {
            const BusyGuard guard(p);
            return p.planner.replan(own, std::move(traffic), deadline_s);
          },
          py::arg("own"), py::arg("traffic"), py::arg("deadline_s"),
          py::call_guard<py::gil_scoped_release>(),
          "Plans again from a new own state (ShipState, t_s on the first plan's clock) with the "
          "traffic "
          "(list of Target, each placed where it was at t = 0 on that clock: Target.at(own.t_s) "
          "is now)")
      .def_property_readonly("scenario", [](const PyPlanner& p) {
        const BusyGuard guard(p);
        return smooth::Problem{p.planner.problem(), p.smoothing};
      });
  m.def(
      "plan_route",
      [](const smooth::Problem& s, double deadline_s) {
        smooth::Problem sc = s;
        py::gil_scoped_release release;
        return smooth::plan_final_route(std::move(sc), deadline_s);
      },
      py::arg("scenario"), py::arg("deadline_s"),
      "Plans, smooths and picks the route within one deadline (what `dqsd plan` does)");
  m.def("planner_names", &plan::Planner::planner_names);
}

/// A target's actual track as an (N, 5) float array: t_s, x_m, y_m, psi_rad, speed_mps.
py::array_t<double> timed_track_array(const std::vector<world::TimedPose>& t) {
  py::array_t<double> a({static_cast<py::ssize_t>(t.size()), py::ssize_t{5}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double row[5] = {t[i].t_s, t[i].pose.p_W.x(), t[i].pose.p_W.y(), t[i].pose.psi_rad,
                           t[i].pose.speed_mps};
    for (py::ssize_t j = 0; j < 5; ++j) m(static_cast<py::ssize_t>(i), j) = row[j];
  }
  return a;
}

/// `dqsd.simulate(path, ...)`: the loop of sim/simulate.hpp on a scenario file (docs/simulate.md).
void bind_simulation(py::module_& m) {
  py::class_<sim::TargetReport>(m, "SimulatedTarget", "What happened to one target (sim/)")
      .def_readonly("id", &sim::TargetReport::id)
      .def_property_readonly(
          "behaviour", [](const sim::TargetReport& t) { return world::to_string(t.behaviour); })
      .def_readonly("least_distance_m", &sim::TargetReport::least_distance_m)
      .def_readonly("least_distance_time_s", &sim::TargetReport::least_distance_time_s)
      .def_readonly("passing_side_changes", &sim::TargetReport::passing_side_changes)
      .def_readonly("altered_at_s", &sim::TargetReport::altered_at_s)
      .def_readonly("returned_at_s", &sim::TargetReport::returned_at_s);
  py::class_<sim::SimulationResult>(m, "SimulationResult", "A simulation's summary and tracks")
      .def_property_readonly(
          "status", [](const sim::SimulationResult& r) { return sim::to_string(r.status); })
      .def_readonly("seed", &sim::SimulationResult::seed)
      .def_readonly("replans", &sim::SimulationResult::replans)
      .def_readonly("manoeuvre_replans", &sim::SimulationResult::manoeuvre_replans)
      .def_readonly("least_distance_m", &sim::SimulationResult::least_distance_m)
      .def_readonly("passage_time_s", &sim::SimulationResult::passage_time_s)
      .def_readonly("straight_time_s", &sim::SimulationResult::straight_time_s)
      .def_readonly("passage_ratio", &sim::SimulationResult::passage_ratio)
      .def_readonly("course_reversals", &sim::SimulationResult::course_reversals)
      .def_readonly("turn_direction_changes", &sim::SimulationResult::turn_direction_changes)
      .def_readonly("passing_side_changes", &sim::SimulationResult::passing_side_changes)
      .def_readonly("targets", &sim::SimulationResult::targets)
      .def_readonly("evaluation", &sim::SimulationResult::evaluation)
      .def_readonly("diagnostics", &sim::SimulationResult::diagnostics)
      .def_property_readonly(
          "planner_ship",
          [](const sim::SimulationResult& r) { return sim::to_string(r.planner_ship); })
      .def_property_readonly(
          "own_ship",
          [](const sim::SimulationResult& r) { return r.actual.own.ship.particulars.name; })
      .def_property_readonly("contact",
                             [](const sim::SimulationResult& r) -> py::object {
                               if (!r.contact) return py::none();
                               return py::make_tuple(r.contact->t_s, r.contact->with);
                             })
      .def_property_readonly("own_track",
                             [](const sim::SimulationResult& r) {
                               plan::Trajectory t;
                               for (const motion::ShipState& s : r.own_track)
                                 t.push_back({s, s.delta_rad});
                               return track_array(t);
                             })
      .def_property_readonly("target_tracks", [](const sim::SimulationResult& r) {
        py::dict d;
        for (const world::TargetShip& t : r.actual.targets)
          d[py::str(t.id)] = timed_track_array(t.track);
        return d;
      });
  m.def(
      "simulate",
      [](const std::string& path, double replan_s, int iterations, std::optional<double> deadline_s,
         std::optional<unsigned> seed, std::optional<double> time_limit_s,
         const std::string& planner_ship, bool replan_on_manoeuvre) {
        const smooth::Problem sc = io::read_scenario(path);
        sim::SimulationOptions o;
        o.replan_on_manoeuvre = replan_on_manoeuvre;
        if (planner_ship != "sailed" && planner_ship != "scenario")
          throw py::value_error("planner_ship = '" + planner_ship +
                                "': must be 'sailed' or 'scenario'");
        o.planner_ship =
            planner_ship == "sailed" ? sim::PlannerShip::sailed : sim::PlannerShip::scenario;
        o.replan_interval_s = replan_s;
        o.iterations = iterations;
        o.deadline_s = deadline_s;
        o.seed = seed;
        o.time_limit_s = time_limit_s;
        py::gil_scoped_release release;
        return sim::simulate(sc, o);
      },
      py::arg("scenario_path"), py::arg("replan_s") = 60.0, py::arg("iterations") = 0,
      py::arg("deadline_s") = py::none(), py::arg("seed") = py::none(),
      py::arg("time_limit_s") = py::none(), py::arg("planner_ship") = "sailed",
      py::arg("replan_on_manoeuvre") = false,
      "Plans, sails on the MMG reference and replans every replan_s (and, with "
      "replan_on_manoeuvre, at once when a target alters) among targets that act "
      "(what `dqsd simulate` does; planner_ship 'sailed' plans for the MMG KVLCC2 sailed, "
      "'scenario' for the scenario's own ship; own_track has the columns of TRACK_COLUMNS, "
      "target_tracks "
      "t_s, x_m, y_m, psi_rad, speed_mps)");
}

/// The benchmark's pieces (bench/bench.hpp), for running its runs elsewhere: one run of the list
/// as a task (bench_run), its record picklable (by the cells of its runs.csv row, exact), and the
/// results written from the records by the same code as `dqsd bench` (benchmarks/distributed).
void bind_bench(py::module_& m) {
  py::class_<bench::BenchConfig>(m, "BenchConfig",
                                 "What `dqsd bench` runs: scenarios x planners x seeds, each run "
                                 "with a time or an iteration budget (bench/bench.hpp)")
      .def(py::init([](std::vector<std::string> scenarios,
                       std::optional<std::vector<std::string>> planners, long long runs,
                       double time_s, long long iterations, long long seed_base, bool smooth) {
             // The ranges of `dqsd bench`'s options, before the narrowing to the config's types.
             if (runs < 1 || runs > 100000)
               throw py::value_error("runs = " + std::to_string(runs) + ": must be in [1, 100000]");
             if (iterations < 0 || iterations > 1000000000LL)
               throw py::value_error("iterations = " + std::to_string(iterations) +
                                     ": must be in [1, 1e9] (0: the time budget)");
             if (seed_base < 0 || seed_base > 4000000000LL)
               throw py::value_error("seed_base = " + std::to_string(seed_base) +
                                     ": must be in [0, 4e9]");
             bench::BenchConfig c;
             c.scenarios = std::move(scenarios);
             c.planners = planners ? *planners : bench::default_planners();
             c.runs = static_cast<int>(runs);
             c.time_s = time_s;
             c.iterations = static_cast<int>(iterations);
             c.seed_base = static_cast<unsigned>(seed_base);
             c.smooth = smooth;
             return c;
           }),
           py::arg("scenarios"), py::arg("planners") = py::none(), py::arg("runs") = 10,
           py::arg("time_s") = 5.0, py::arg("iterations") = 0, py::arg("seed_base") = 1,
           py::arg("smooth") = true,
           "scenarios: scenario files (as the workers see them); planners: default every planner")
      .def_readonly("scenarios", &bench::BenchConfig::scenarios)
      .def_readonly("planners", &bench::BenchConfig::planners)
      .def_readonly("runs", &bench::BenchConfig::runs)
      .def_readonly("time_s", &bench::BenchConfig::time_s)
      .def_readonly("iterations", &bench::BenchConfig::iterations)
      .def_readonly("seed_base", &bench::BenchConfig::seed_base)
      .def_readonly("smooth", &bench::BenchConfig::smooth)
      .def("run_count", &bench::run_count, "The size of the run list")
      .def(
          "slot",
          [](const bench::BenchConfig& c, std::size_t index) {
            const bench::RunSlot s = bench::run_slot(c, index);
            return py::make_tuple(c.scenarios[s.scenario], c.planners[s.planner], s.run);
          },
          py::arg("index"), "(scenario file, planner, run) of run `index` of the list")
      .def(py::pickle(
          [](const bench::BenchConfig& c) {
            return py::make_tuple(c.scenarios, c.planners, c.runs, c.time_s, c.iterations,
                                  c.seed_base, c.smooth);
          },
          [](const py::tuple& t) {
            if (t.size() != 7) throw std::runtime_error("BenchConfig: a bad pickled state");
            bench::BenchConfig c;
            c.scenarios = t[0].cast<std::vector<std::string>>();
            c.planners = t[1].cast<std::vector<std::string>>();
            c.runs = t[2].cast<int>();
            c.time_s = t[3].cast<double>();
            c.iterations = t[4].cast<int>();
            c.seed_base = t[5].cast<unsigned>();
            c.smooth = t[6].cast<bool>();
            return c;
          }));

  py::class_<bench::RunRecord>(m, "BenchRecord",
                               "One run's record: the fields of a runs.csv row (NaN where a "
                               "metric does not apply)")
      .def_readonly("index", &bench::RunRecord::index)
      .def_readonly("scenario", &bench::RunRecord::scenario)
      .def_readonly("planner", &bench::RunRecord::planner)
      .def_readonly("run", &bench::RunRecord::run)
      .def_readonly("seed", &bench::RunRecord::seed)
      .def_property_readonly(
          "status",
          [](const bench::RunRecord& r) { return std::string(plan::to_string(r.status)); })
      .def_readonly("time_s", &bench::RunRecord::time_s)
      .def_readonly("cost", &bench::RunRecord::cost)
      .def(
          "as_dict",
          [](const bench::RunRecord& r) {
            py::dict d;
            const std::vector<std::string> names = bench::column_names();
            const std::vector<std::string> cells = bench::record_cells(r);
            for (std::size_t i = 0; i < names.size(); ++i) d[py::str(names[i])] = cells[i];
            return d;
          },
          "The runs.csv row as a dict of column name to its text")
      .def("__repr__",
           [](const bench::RunRecord& r) {
             return "<dqsd.BenchRecord " + std::to_string(r.index) + ": " + r.planner + " on " +
                    r.scenario + ", seed " + std::to_string(r.seed) + ", " +
                    plan::to_string(r.status) + ">";
           })
      .def(py::pickle(
          [](const bench::RunRecord& r) { return py::tuple(py::cast(bench::record_cells(r))); },
          [](const py::tuple& cells) {
            return bench::record_from_cells(cells.cast<std::vector<std::string>>());
          }));

  m.attr("BENCH_COLUMNS") = py::tuple(py::cast(bench::column_names()));
  m.def("bench_default_planners", &bench::default_planners,
        "Every planner, in the registry's order: the default of `dqsd bench --planners`");
  m.def(
      "bench_check", [](const bench::BenchConfig& c) { bench::check_config(c); }, py::arg("config"),
      py::call_guard<py::gil_scoped_release>(),
      "Checks the configuration as `dqsd bench` does before any run (planners, budgets, the "
      "scenario files read); ValueError naming the option or the file, line and key");
  m.def(
      "bench_run",
      [](const bench::BenchConfig& c, std::size_t index) {
        const bench::RunSlot s = bench::run_slot(c, index);
        const smooth::Problem sc = io::read_scenario(c.scenarios[s.scenario]);
        return bench::run_at(c, sc, index);
      },
      py::arg("config"), py::arg("index"), py::call_guard<py::gil_scoped_release>(),
      "Runs run `index` of the configuration's list (scenario-major, then planner, then run), "
      "as `dqsd bench` runs it; the GIL is released meanwhile");
  m.def(
      "bench_write",
      [](const std::string& dir, const bench::BenchConfig& c,
         std::vector<bench::RunRecord> records) {
        std::sort(
            records.begin(), records.end(),
            [](const bench::RunRecord& a, const bench::RunRecord& b) { return a.index < b.index; });
        for (std::size_t i = 1; i < records.size(); ++i) {
          if (records[i].index == records[i - 1].index)
            throw py::value_error("run " + std::to_string(records[i].index) + " given twice");
        }
        bench::write_results(dir, c, records);
      },
      py::arg("dir"), py::arg("config"), py::arg("records"),
      "Writes runs.csv, summary.md, one OMPL log per scenario and manifest.json into dir, as "
      "`dqsd bench` does (the records in the run list's order)");
  m.def("prepare_output_dir", &io::prepare_output_dir, py::arg("dir"), py::arg("force") = false,
        "Makes an output directory; an existing non-empty one is a ValueError unless force");
}

}  // namespace

PYBIND11_MODULE(dqsd, m) {
  m.doc() = "dqsd: ship route planning with Dynamic Quaternion Ship Domains (C++ library binding)";
  // pybind11's translator type takes the exception_ptr by value.
  py::register_exception_translator(
      [](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
        try {
          if (p) std::rethrow_exception(p);
        } catch (const io::InputError& e) {
          PyErr_SetString(PyExc_ValueError, e.what());
        }
      });
  std::vector<std::string> columns(std::begin(kTrackColumns), std::end(kTrackColumns));
  m.attr("TRACK_COLUMNS") = py::tuple(py::cast(columns));
  bind_scenario(m);
  bind_state(m);
  bind_results(m);
  bind_planning(m);
  bind_simulation(m);
  bind_bench(m);
  m.def(
      "domain", &domain_at, py::arg("speed_kn"), py::arg("rudder_deg"),
      py::arg("human") = std::vector<double>{0.0, 0.0, 0.0},
      py::arg("env") = std::vector<double>{1.0, 0.0, 0.0, 0.0},
      py::arg("ship") = ship::default_preset_name(), py::arg("alpha") = 0.75,
      "The DQSD of one ship at one instant (eq. 6): a dict of Q (eq. 15), C, k and the radii C·Q");
}
