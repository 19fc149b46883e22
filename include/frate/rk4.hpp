#pragma once
// Classical fourth-order Runge-Kutta with a fixed step, for any system
// sys(t, y, dydt) over n doubles. It knows nothing about railcars: the model is
// the callable. Storage is allocated once, in the constructor.
//
//   k1 = f(t, y)            (or given: the caller's evaluation at the accepted state)
//   k2 = f(t + h/2, y + h/2·k1)
//   k3 = f(t + h/2, y + h/2·k2)
//   k4 = f(t + h, y + h·k3)
//   y <- y + h/6·(k1 + 2k2 + 2k3 + k4)

#include <cstddef>
#include <vector>

namespace frate {

class Rk4 {
 public:
  explicit Rk4(std::size_t n) : n_(n), k1_(n), k_(n), sum_(n), tmp_(n) {}

  std::size_t size() const { return n_; }

  /// One step from (t, y): evaluates k1 itself.
  template <class Sys>
  void step(Sys&& sys, double t, double* y, double h) {
    sys(t, static_cast<const double*>(y), k1_.data());
    step_from(sys, t, y, h, k1_.data());
  }

  /// One step from (t, y) with k1 = f(t, y) already evaluated by the caller.
  /// The weighted sum k1 + 2k2 + 2k3 is accumulated as the stages go, in the order of the
  /// formula above, so that each stage's slope is read once and one buffer serves k2..k4.
  template <class Sys>
  void step_from(Sys&& sys, double t, double* y, double h, const double* k1) {
    const double hh = 0.5 * h;
    double* tmp = tmp_.data();
    double* k = k_.data();
    double* sum = sum_.data();
    for (std::size_t i = 0; i < n_; ++i) tmp[i] = y[i] + hh * k1[i];
    sys(t + hh, static_cast<const double*>(tmp), k);  // k2
    for (std::size_t i = 0; i < n_; ++i) {
      sum[i] = k1[i] + 2.0 * k[i];
      tmp[i] = y[i] + hh * k[i];
    }
    sys(t + hh, static_cast<const double*>(tmp), k);  // k3
    for (std::size_t i = 0; i < n_; ++i) {
      sum[i] += 2.0 * k[i];
      tmp[i] = y[i] + h * k[i];
    }
    sys(t + h, static_cast<const double*>(tmp), k);  // k4
    const double h6 = h / 6.0;
    for (std::size_t i = 0; i < n_; ++i) y[i] += h6 * (sum[i] + k[i]);
  }

 private:
  std::size_t n_;
  std::vector<double> k1_, k_, sum_, tmp_;  // k1 (step() only), k2..k4, k1+2k2+2k3, stage state
};

}  // namespace frate
