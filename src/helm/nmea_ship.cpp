// The simulated ship of the NMEA loop (include/dqsd/helm/nmea_ship.hpp).
#include "dqsd/helm/nmea_ship.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/domain/polygon.hpp"
#include "dqsd/io/ais_encoder.hpp"
#include "dqsd/io/nmea.hpp"
#include "dqsd/motion/heading_autopilot.hpp"
#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/sim/targets.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::helm {

const char* to_string(NmeaShipStatus s) {
  switch (s) {
    case NmeaShipStatus::sailing:
      return "sailing";
    case NmeaShipStatus::reached_goal:
      return "reached_goal";
    case NmeaShipStatus::time_limit:
      return "time_limit";
    case NmeaShipStatus::contact:
      return "contact";
  }
  return "?";
}

namespace {

/// A target's MMSI in the simulation: 563 200 001, 563 200 002, ... (Singapore's MID, as the
/// shipped AIS samples use).
std::uint32_t target_mmsi(std::size_t i) {
  return 563200001u + static_cast<std::uint32_t>(i);
}

std::string ais_name(const std::string& id) {
  std::string n;
  for (char c : id) n.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  return n.substr(0, 20);
}

}  // namespace

struct NmeaShip::Impl {
  plan::Problem sc;
  NmeaShipOptions o;
  motion::MmgParameters params = motion::MmgParameters::kvlcc2();
  motion::MmgModel mmg;
  motion::HeadingAutopilot autopilot;
  motion::ShipState s;
  double heading_order_rad = 0.0;
  std::vector<sim::TargetMover> movers;
  domain::Polygon own_hull_B;
  std::vector<domain::Polygon> target_hulls_B;
  double next_report_s = 0.0, next_ais_s = 0.0, next_static_s = 0.0;
  double xte_sq_sum = 0.0;
  int sequence = 0;
  long steps = 0;

  Impl(plan::Problem scenario, NmeaShipOptions options)
      : sc(std::move(scenario)),
        o(options),
        mmg(params, motion::MmgModel::propeller_for_speed(params, sc.own.speed_mps)),
        autopilot(motion::HeadingAutopilot::for_ship(params.L, sc.own.speed_mps,
                                                     sc.own.ship.particulars.rudder.max_rad)) {
    s.x_W_m = sc.own.start_W.x();
    s.y_W_m = sc.own.start_W.y();
    s.psi_rad = sc.own.heading_rad;
    s.u_mps = sc.own.speed_mps;
    heading_order_rad = sc.own.heading_rad;
    for (const world::TargetShip& t : sc.targets) {
      movers.emplace_back(t, sc.colregs);
      target_hulls_B.push_back(domain::hull_rectangle(t.length_m, t.beam_m));
    }
    const auto& part = sc.own.ship.particulars;
    own_hull_B = domain::hull_rectangle(part.length_m, part.beam_m);
    if (o.time_limit_s <= 0.0) {
      const double straight =
          std::max((sc.goal.p_W - sc.own.start_W).norm() - sc.goal.radius_m, 0.0);
      o.time_limit_s = 3.0 * std::max(straight / sc.own.speed_mps, 60.0);
    }
  }

  void reports(std::vector<std::string>* out, NmeaShipResult* r) {
    const double t_unix = o.start_unix_s + s.t_s;
    if (s.t_s + 1e-9 >= next_report_s) {
      next_report_s += o.report_s;
      const world::GeoPoint g = sc.projection.to_geo({s.x_W_m, s.y_W_m});
      const Eigen::Vector2d v = colregs::velocity_W(s);
      double cog = units::to_deg(std::atan2(v.y(), v.x()));
      if (cog < 0.0) cog += 360.0;
      out->push_back(io::format_rmc("GP", t_unix, true, g.lat_deg, g.lon_deg,
                                    v.norm() / units::kKnot_mps, cog));
      out->push_back(io::format_hdt("HE", units::to_deg(s.psi_rad)));  // written in [0, 360)
      out->push_back(io::format_rot("TI", units::to_deg(s.r_radps) * 60.0));
      r->own_track.push_back(s);
    }
    if (s.t_s + 1e-9 >= next_ais_s) {
      next_ais_s += o.ais_s;
      for (std::size_t i = 0; i < movers.size(); ++i) {
        const world::TargetPose p = movers[i].pose();
        const world::GeoPoint g = sc.projection.to_geo(p.p_W);
        io::AisPositionReport a;
        a.mmsi = target_mmsi(i);
        a.lat_deg = g.lat_deg;
        a.lon_deg = g.lon_deg;
        a.sog_kn = p.speed_mps / units::kKnot_mps;
        double course = units::to_deg(std::remainder(p.psi_rad, 2 * units::kPi));
        if (course < 0.0) course += 360.0;
        a.cog_deg = course;
        a.heading_deg = static_cast<int>(std::lround(course)) % 360;
        a.utc_second = static_cast<int>(std::fmod(std::floor(t_unix), 60.0));
        const bool class_b = sc.targets[i].length_m < 30.0;
        for (std::string& l :
             class_b ? io::ais_type18_sentences(a, t_unix) : io::ais_type1_sentences(a, t_unix))
          out->push_back(std::move(l));
      }
    }
    if (s.t_s + 1e-9 >= next_static_s) {
      next_static_s += o.ais_static_s;
      for (std::size_t i = 0; i < movers.size(); ++i) {
        const world::TargetShip& t = sc.targets[i];
        if (t.length_m < 30.0) continue;
        io::AisStaticReport st;
        st.mmsi = target_mmsi(i);
        st.name = ais_name(t.id);
        st.ship_type = 70;  // cargo
        const int half_l = static_cast<int>(std::lround(t.length_m / 2.0));
        const int half_b = static_cast<int>(std::lround(t.beam_m / 2.0));
        st.to_bow_m = half_l;
        st.to_stern_m = static_cast<int>(std::lround(t.length_m)) - half_l;
        st.to_port_m = half_b;
        st.to_starboard_m = static_cast<int>(std::lround(t.beam_m)) - half_b;
        for (std::string& l : io::ais_type5_sentences(st, sequence++ % 10, t_unix))
          out->push_back(std::move(l));
      }
    }
  }

  /// One model step: the targets (seeing the own ship's state at the step's start), the own
  /// ship, then the least distances, contacts and the goal.
  void step(NmeaShipResult* r) {
    const double dt = o.step_s;
    for (sim::TargetMover& m : movers) m.step(s, dt);
    const double delta = autopilot.order(s, heading_order_rad);
    s = mmg.rk4_step(s, delta, dt);
    ++steps;
    r->t_s = s.t_s;
    const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
    const domain::Polygon hull = domain::to_world(own_hull_B, p, s.psi_rad);
    for (std::size_t i = 0; i < movers.size(); ++i) {
      const world::TargetPose tp = movers[i].pose();
      const double d = (tp.p_W - p).norm();
      if (!r->least_distance_m || d < *r->least_distance_m) r->least_distance_m = d;
      const double reach = 0.5 * (sc.own.ship.particulars.length_m + sc.targets[i].length_m);
      if (d <= reach &&
          world::rings_overlap(hull, domain::to_world(target_hulls_B[i], tp.p_W, tp.psi_rad))) {
        r->status = NmeaShipStatus::contact;
        r->contact_with = sc.targets[i].id;
      }
    }
    if (steps % 10 == 0) {
      for (const world::MapPolygon& a : sc.map.polygons) {
        if (world::overlaps(hull, a)) {
          r->status = NmeaShipStatus::contact;
          r->contact_with = a.id;
        }
      }
    }
    if (r->status == NmeaShipStatus::sailing) {
      if ((p - sc.goal.p_W).norm() <= sc.goal.radius_m) {
        r->status = NmeaShipStatus::reached_goal;
      } else if (s.t_s >= o.time_limit_s - 1e-9) {
        r->status = NmeaShipStatus::time_limit;
      }
    }
  }
};

NmeaShip::NmeaShip(plan::Problem scenario, NmeaShipOptions options)
    : impl_(std::make_unique<Impl>(std::move(scenario), options)) {}

NmeaShip::~NmeaShip() = default;

double NmeaShip::time_unix_s() const {
  return impl_->o.start_unix_s + impl_->s.t_s;
}

void NmeaShip::feed(std::string_view line) {
  ++result_.lines;
  const io::NmeaParsed p = io::parse_nmea(line);
  if (p.status != io::NmeaStatus::ok) {
    ++result_.bad;
    return;
  }
  const std::vector<std::string>& f = p.sentence.fields;
  // A number field, or nothing (a bad one counted): what comes over the wire is never trusted.
  const auto number = [&](const std::string& v) -> std::optional<double> {
    double x = 0.0;
    const char* end = v.data() + v.size();
    const auto r = std::from_chars(v.data(), end, x);
    if (v.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(x)) {
      ++result_.bad;
      return std::nullopt;
    }
    return x;
  };
  if (p.sentence.formatter == "APB" && f.size() >= 14) {
    if (f[0] != "A" || f[12].empty()) {
      ++result_.apb_invalid;  // do not steer on it: hold the heading ordered
      return;
    }
    const std::optional<double> heading = number(f[12]);
    if (!heading) return;
    ++result_.apb;
    impl_->heading_order_rad = units::deg(*heading);
  } else if (p.sentence.formatter == "XTE" && f.size() >= 4 && f[0] == "A" && !f[2].empty()) {
    const std::optional<double> nm = number(f[2]);
    if (!nm) return;
    const double e = std::abs(*nm) * units::kNauticalMile_m;
    ++result_.xte;
    result_.xte_max_m = std::max(result_.xte_max_m, e);
    impl_->xte_sq_sum += e * e;
    result_.xte_rms_m = std::sqrt(impl_->xte_sq_sum / static_cast<double>(result_.xte));
  }
}

std::vector<std::string> NmeaShip::advance(double dt_s) {
  std::vector<std::string> out;
  if (impl_->steps == 0 && result_.own_track.empty()) impl_->reports(&out, &result_);
  const double t_end = impl_->s.t_s + dt_s;
  while (!finished() && impl_->s.t_s + 0.5 * impl_->o.step_s < t_end) {
    impl_->step(&result_);
    impl_->reports(&out, &result_);
  }
  return out;
}

}  // namespace dqsd::helm
