#pragma once
// Flange contact as a stiff lateral spring beyond the flangeway clearance
// (docs/contact.md §6). A force element like those of src/elements/force_elements.hpp.

#include <cmath>

namespace frate::contact {

/// Flange contact: a dead band of half-width gap, then a stiff spring and damper that
/// only push the wheelset back (the flange cannot pull the wheel towards the rail).
///   F = 0                                         |y| <= gap
///   F = -s·max(0, k·(|y| - gap) + c·s·ẏ)          |y| >  gap, s = sign(y)
/// y = wheelset lateral displacement relative to the track, in (y > 0 towards the left
/// rail); F = lateral force on the wheelset, lb. Continuous at |y| = gap when s·ẏ <= 0;
/// F·s <= 0 always (restoring). gap = flangeway clearance, k = flange contact stiffness.
struct FlangeContact {
  double gap_in = 0.0;         // flangeway clearance, in
  double k_lb_per_in = 0.0;    // lateral stiffness in flange contact, lb/in
  double c_lb_s_per_in = 0.0;  // damping in flange contact, lb·s/in

  bool in_contact(double y_in) const noexcept { return std::abs(y_in) > gap_in; }

  double force(double y_in, double y_rate_in_per_s) const noexcept {
    const double a = std::abs(y_in);
    if (!(a > gap_in)) return 0.0;
    const double s = y_in < 0.0 ? -1.0 : 1.0;
    const double push = k_lb_per_in * (a - gap_in) + c_lb_s_per_in * s * y_rate_in_per_s;
    return push > 0.0 ? -s * push : 0.0;
  }

  /// Stored energy ½·k·(|y| - gap)² beyond the gap, else 0, in·lb.
  double energy(double y_in) const noexcept {
    const double e = std::abs(y_in) - gap_in;
    return e > 0.0 ? 0.5 * k_lb_per_in * e * e : 0.0;
  }
};

/// Nadal's limit (Nadal 1908; Iwnicki, Handbook of Railway Vehicle Dynamics, ch. 8): the
/// single-wheel L/V at which a flange of angle δ (rad, to the horizontal) with friction
/// coefficient μ at the flange contact starts to climb the rail,
///   (L/V)_limit = (tan δ − μ)/(1 + μ·tan δ)
/// e.g. δ = 75°, μ = 0.5: 1.128. (docs/contact.md §6.1.)
inline double nadal_limit(double flange_angle_rad, double mu) noexcept {
  const double t = std::tan(flange_angle_rad);
  return (t - mu) / (1.0 + mu * t);
}

}  // namespace frate::contact
