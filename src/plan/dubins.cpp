#include "dubins.hpp"

#include <cmath>
#include <limits>

#include "dqsd/units.hpp"

namespace dqsd::plan::detail {
namespace {

double mod2pi(double x) {
  const double r = std::fmod(x, 2.0 * units::kPi);
  return r < 0.0 ? r + 2.0 * units::kPi : r;
}

DubinsPath word(char a, char b, char c, double t, double p, double q) {
  DubinsPath w;
  w.word = {a, b, c};
  w.length = {t, p, q};
  w.valid = std::isfinite(t) && std::isfinite(p) && std::isfinite(q);
  return w;
}

}  // namespace

DubinsPath shortest_dubins(const Pose2& a, const Pose2& b, double rho) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d = std::hypot(dx, dy) / rho, phi = std::atan2(dy, dx);
  const double al = mod2pi(a.theta - phi), be = mod2pi(b.theta - phi);
  const double sa = std::sin(al), sb = std::sin(be), ca = std::cos(al), cb = std::cos(be),
               cab = std::cos(al - be);
  DubinsPath best;
  double best_len = std::numeric_limits<double>::infinity();
  const auto consider = [&](const DubinsPath& w) {
    if (w.valid && w.total() < best_len) {
      best = w;
      best_len = w.total();
    }
  };
  // Shkel & Lumelsky (2001), Table 1 / eq. (5)-(10) in normalised form.
  {  // LSL
    const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
    if (p2 >= 0.0) {
      const double th = std::atan2(cb - ca, d + sa - sb);
      consider(word('L', 'S', 'L', mod2pi(th - al), std::sqrt(p2), mod2pi(be - th)));
    }
  }
  {  // RSR
    const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
    if (p2 >= 0.0) {
      const double th = std::atan2(ca - cb, d - sa + sb);
      consider(word('R', 'S', 'R', mod2pi(al - th), std::sqrt(p2), mod2pi(th - be)));
    }
  }
  {  // LSR
    const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      consider(word('L', 'S', 'R', mod2pi(th - al), p, mod2pi(th - be)));
    }
  }
  {  // RSL
    const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      consider(word('R', 'S', 'L', mod2pi(al - th), p, mod2pi(be - th)));
    }
  }
  {  // RLR
    const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
    if (std::abs(c) <= 1.0) {
      const double p = mod2pi(2.0 * units::kPi - std::acos(c));
      const double t = mod2pi(al - std::atan2(ca - cb, d - sa + sb) + 0.5 * p);
      consider(word('R', 'L', 'R', t, p, mod2pi(al - be - t + p)));
    }
  }
  {  // LRL
    const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
    if (std::abs(c) <= 1.0) {
      const double p = mod2pi(2.0 * units::kPi - std::acos(c));
      const double t = mod2pi(-al - std::atan2(ca - cb, d + sa - sb) + 0.5 * p);
      consider(word('L', 'R', 'L', t, p, mod2pi(be - al - t + p)));
    }
  }
  return best;
}

Pose2 dubins_point(const Pose2& a, const DubinsPath& path, double rho, double s_m) {
  double s = std::max(0.0, s_m / rho);
  double x = 0.0, y = 0.0, th = a.theta;
  for (int i = 0; i < 3 && s > 0.0; ++i) {
    const double v = std::min(s, path.length[static_cast<std::size_t>(i)]);
    s -= v;
    switch (path.word[static_cast<std::size_t>(i)]) {
      case 'L':
        x += std::sin(th + v) - std::sin(th);
        y += -std::cos(th + v) + std::cos(th);
        th += v;
        break;
      case 'R':
        x += -std::sin(th - v) + std::sin(th);
        y += std::cos(th - v) - std::cos(th);
        th -= v;
        break;
      default:
        x += v * std::cos(th);
        y += v * std::sin(th);
    }
  }
  return {a.x + rho * x, a.y + rho * y, std::remainder(th, 2.0 * units::kPi)};
}

}  // namespace dqsd::plan::detail
