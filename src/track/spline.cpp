// CubicSpline: the C2 cubic spline with end slopes from the end cubics (exact on cubics).
//
// Slopes m_i at the knots solve, for 0 < i < n-1 (h_i = x_{i+1} - x_i, d_i = (y_{i+1} - y_i)/h_i),
//   h_i m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_{i-1} m_{i+1} = 3 (h_i d_{i-1} + h_{i-1} d_i)
// (continuity of the second derivative), with m_0 and m_{n-1} the slopes of the
// interpolating polynomial through the first (last) min(n, 4) points. The system is
// strictly diagonally dominant; the Thomas algorithm solves it. Between knots the cubic
// Hermite form in (y_i, m_i).

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

namespace frate {

namespace {

// slope at x[at] of the polynomial through points first..first+k-1
double end_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t first, std::size_t k,
                 std::size_t at) {
  double slope = 0.0;
  for (std::size_t j = first; j < first + k; ++j) {
    // derivative of the Lagrange basis L_j at x[at]
    double dl = 0.0;
    if (j == at) {
      for (std::size_t q = first; q < first + k; ++q)
        if (q != j) dl += 1.0 / (x[j] - x[q]);
    } else {
      double num = 1.0, den = 1.0;
      for (std::size_t q = first; q < first + k; ++q) {
        if (q == j) continue;
        den *= x[j] - x[q];
        if (q != at) num *= x[at] - x[q];
      }
      dl = num / den;
    }
    slope += y[j] * dl;
  }
  return slope;
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> x, const std::vector<std::vector<double>>& channels) : x_(std::move(x)) {
  const std::size_t n = x_.size();
  if (n < 2) throw Error(fmt::format("CubicSpline: {} points, at least 2 are needed", n));
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(x_[i + 1] > x_[i])) throw Error(fmt::format("CubicSpline: abscissa {} does not increase", i + 1));
  for (const auto& c : channels)
    if (c.size() != n) throw Error(fmt::format("CubicSpline: a channel has {} values for {} points", c.size(), n));

  // a uniform grid allows direct indexing
  h_ = (x_.back() - x_.front()) / static_cast<double>(n - 1);
  uniform_ = true;
  for (std::size_t i = 0; i + 1 < n && uniform_; ++i) uniform_ = std::fabs(x_[i + 1] - x_[i] - h_) <= 1e-9 * h_;

  const std::size_t k = std::min<std::size_t>(n, 4);
  std::vector<double> c_prime(n), rhs(n);
  for (const auto& y : channels) {
    std::vector<double> m(n);
    if (n == 2) {
      m[0] = m[1] = (y[1] - y[0]) / (x_[1] - x_[0]);
    } else {
      // tridiagonal rows: a m_{i-1} + b m_i + c m_{i+1} = r; ends fixed
      const double m0 = end_slope(x_, y, 0, k, 0);
      const double mn = end_slope(x_, y, n - k, k, n - 1);
      // forward sweep
      c_prime[0] = 0.0;
      rhs[0] = m0;
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
        const double d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1;
        const double a = h1, b = 2.0 * (h0 + h1), c = h0;
        double r = 3.0 * (h1 * d0 + h0 * d1);
        const double denom = b - a * c_prime[i - 1];
        r -= a * rhs[i - 1];
        c_prime[i] = c / denom;
        rhs[i] = r / denom;
      }
      m[n - 1] = mn;
      for (std::size_t i = n - 1; i-- > 1;) m[i] = rhs[i] - c_prime[i] * m[i + 1];
      m[0] = m0;
    }
    y_.push_back(y);
    m_.push_back(std::move(m));
  }
}

std::size_t CubicSpline::interval(double xq) const {
  const std::size_t n = x_.size();
  if (uniform_) {
    const double u = (xq - x_.front()) / h_;
    std::size_t i = u <= 0.0 ? 0 : static_cast<std::size_t>(u);
    if (i > n - 2) i = n - 2;
    // rounding at a knot: step to the interval that holds xq
    if (i + 1 < n - 1 && xq >= x_[i + 1]) ++i;
    if (i > 0 && xq < x_[i]) --i;
    return i;
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), xq);
  const std::size_t j = static_cast<std::size_t>(it - x_.begin());
  return j == 0 ? 0 : std::min(j - 1, n - 2);
}

void CubicSpline::evaluate(std::size_t c, double xq, double& value, double& slope) const {
  const std::vector<double>& y = y_[c];
  const std::vector<double>& m = m_[c];
  if (xq < x_.front()) { value = y.front(); slope = 0.0; return; }
  if (xq > x_.back()) { value = y.back(); slope = 0.0; return; }
  const std::size_t i = interval(xq);
  const double h = x_[i + 1] - x_[i];
  const double t = (xq - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  // cubic Hermite basis
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  const double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t, d11 = 3 * t2 - 2 * t;
  value = h00 * y[i] + h10 * h * m[i] + h01 * y[i + 1] + h11 * h * m[i + 1];
  slope = (d00 * y[i] + d01 * y[i + 1]) / h + d10 * m[i] + d11 * m[i + 1];
}

void CubicSpline::evaluate_all(double xq, double* value, double* slope) const {
  for (std::size_t c = 0; c < y_.size(); ++c) evaluate(c, xq, value[c], slope[c]);
}

}  // namespace frate
