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
  explicit Rk4(std::size_t n) : n_(n), k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}

  std::size_t size() const { return n_; }

  /// One step from (t, y): evaluates k1 itself.
  template <class Sys>
  void step(Sys&& sys, double t, double* y, double h) {
    sys(t, static_cast<const double*>(y), k1_.data());
    step_from(sys, t, y, h, k1_.data());
  }

  /// One step from (t, y) with k1 = f(t, y) already evaluated by the caller.
  template <class Sys>
  void step_from(Sys&& sys, double t, double* y, double h, const double* k1) {
    const double hh = 0.5 * h;
    double* tmp = tmp_.data();
    for (std::size_t i = 0; i < n_; ++i) tmp[i] = y[i] + hh * k1[i];
    sys(t + hh, static_cast<const double*>(tmp), k2_.data());
    for (std::size_t i = 0; i < n_; ++i) tmp[i] = y[i] + hh * k2_[i];
    sys(t + hh, static_cast<const double*>(tmp), k3_.data());
    for (std::size_t i = 0; i < n_; ++i) tmp[i] = y[i] + h * k3_[i];
    sys(t + h, static_cast<const double*>(tmp), k4_.data());
    const double h6 = h / 6.0;
    for (std::size_t i = 0; i < n_; ++i)
      y[i] += h6 * (k1[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }

 private:
  std::size_t n_;
  std::vector<double> k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace frate
