// Central-difference Jacobian with Richardson extrapolation, and the frequency response
// of a linear system with an input and its rate. docs/linear.md §1, §3.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/linear.hpp"

namespace frate::linear {

Eigen::MatrixXd jacobian(const VectorFunction& f, const std::vector<double>& x0, int n_out,
                         const std::vector<double>& scale, const JacobianOptions& opt) {
  const int n = static_cast<int>(x0.size());
  Eigen::MatrixXd jac(n_out, n);
  std::vector<double> x(x0);
  Eigen::VectorXd fp(n_out), fm(n_out);
  // central difference of column j at step h
  auto central = [&](int j, double h) {
    x[j] = x0[j] + h;
    f(x.data(), fp.data());
    x[j] = x0[j] - h;
    f(x.data(), fm.data());
    x[j] = x0[j];
    return Eigen::VectorXd((fp - fm) / (2.0 * h));
  };
  for (int j = 0; j < n; ++j) {
    const double s = scale.empty() ? 1.0 : scale[j];
    const double h = opt.rel_step * std::max(std::abs(x0[j]), s);
    if (opt.richardson) {
      const Eigen::VectorXd d1 = central(j, h);
      const Eigen::VectorXd d2 = central(j, 0.5 * h);
      jac.col(j) = (4.0 * d2 - d1) / 3.0;
    } else {
      jac.col(j) = central(j, h);
    }
  }
  return jac;
}

std::vector<double> log_frequencies(double from_hz, double to_hz, int points) {
  if (!(from_hz > 0.0) || !(to_hz > from_hz) || points < 2)
    throw Error(fmt::format("frequency range {} .. {} Hz with {} points: need 0 < from < to and points >= 2",
                            from_hz, to_hz, points));
  std::vector<double> f(points);
  const double a = std::log(from_hz), b = std::log(to_hz);
  for (int i = 0; i < points; ++i) f[i] = std::exp(a + (b - a) * i / (points - 1));
  f.front() = from_hz;
  f.back() = to_hz;
  return f;
}

FrequencyResponse frequency_response(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                     const Eigen::VectorXd& bd, const Eigen::MatrixXd& c,
                                     const Eigen::VectorXd& d, const Eigen::VectorXd& dd,
                                     const std::vector<double>& frequency_hz) {
  using cd = std::complex<double>;
  const int n = static_cast<int>(a.rows());
  const int n_out = static_cast<int>(c.rows());
  FrequencyResponse out;
  out.frequency_hz = frequency_hz;
  const Eigen::MatrixXcd ac = a.cast<cd>();
  for (double f : frequency_hz) {
    const cd jw(0.0, 2.0 * std::numbers::pi * f);
    Eigen::MatrixXcd m = -ac;
    m.diagonal().array() += jw;
    const Eigen::VectorXcd rhs = b.cast<cd>() + jw * bd.cast<cd>();
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(m);
    const Eigen::VectorXcd x = lu.solve(rhs);
    const double resid = (m * x - rhs).norm();
    if (!x.allFinite() || resid > 1e-8 * (rhs.norm() + m.norm() * x.norm()))
      throw NumericalError(0.0, "", fmt::format("frequency response: jw·I - A is singular at {} Hz", f));
    out.state.emplace_back(x.data(), x.data() + n);
    if (n_out > 0) {
      const Eigen::VectorXcd z = c.cast<cd>() * x + d.cast<cd>() + jw * dd.cast<cd>();
      out.output.emplace_back(z.data(), z.data() + n_out);
    } else {
      out.output.emplace_back();
    }
  }
  return out;
}

}  // namespace frate::linear
