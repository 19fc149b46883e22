// TrackInterpolant: the local piecewise cubic of docs/track.md §2.
//
// Per interval [x_q, x_q+1] (h = x_q+1 - x_q), D3(k) the third divided difference of the
// samples k..k+3:
//   kink at knot i:      min(|D3(i-2)|, |D3(i-1)|) > k_kink · max(|D3(i-3)|, |D3(i)|)
//                        (the stencils across i are rough, those ending or starting at i smooth)
//   kink inside q:       min(|D3(q-2)|, |D3(q)|) > k_kink · max(|D3(q-3)|, |D3(q+1)|)
//                        and the cubics through q-3..q and q+1..q+4 cross inside the interval
//   inside q:            those two cubics, each on its side of the crossing (Harten 1989)
//   within 2 of a kink:  the ENO cubic (Harten, Engquist, Osher, Chakravarthy 1987): from
//                        q, q+1 add the neighbour on the side of the smaller |D2|, then the one
//                        on the side of the smaller |D3|
//   elsewhere:           the cubic Hermite with slopes m_i = the derivative at x_i of the
//                        quartic through i-2..i+2 (exact for quartics), C1
// Every test reads samples q-6..q+7 at most, so a window of the file that holds them gives
// the interval the same coefficients as the whole file.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

namespace frate {

namespace {

using Cubic = std::array<double, 4>;  // a0 + a1 u + a2 u^2 + a3 u^3

// the cubic through (x_k.., y_k..) k..k+3 in u = x - x0, from its Newton form
Cubic newton_cubic(const double* x, const double* y, std::size_t k, double x0) {
  const double f01 = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  const double f12 = (y[k + 2] - y[k + 1]) / (x[k + 2] - x[k + 1]);
  const double f23 = (y[k + 3] - y[k + 2]) / (x[k + 3] - x[k + 2]);
  const double f012 = (f12 - f01) / (x[k + 2] - x[k]);
  const double f123 = (f23 - f12) / (x[k + 3] - x[k + 1]);
  const double f0123 = (f123 - f012) / (x[k + 3] - x[k]);
  const double c[4] = {y[k], f01, f012, f0123};
  const double a[3] = {x[k] - x0, x[k + 1] - x0, x[k + 2] - x0};
  // P = c3; P = P (u - a2) + c2; P = P (u - a1) + c1; P = P (u - a0) + c0
  Cubic p{c[3], 0.0, 0.0, 0.0};
  int deg = 0;
  for (int j = 2; j >= 0; --j) {
    // P <- P (u - a_j) + c_j
    for (int d = deg + 1; d >= 1; --d) p[static_cast<std::size_t>(d)] = p[static_cast<std::size_t>(d - 1)] - a[j] * p[static_cast<std::size_t>(d)];
    p[0] = -a[j] * p[0] + c[j];
    ++deg;
  }
  return p;
}

double third_difference(const double* x, const double* y, std::size_t k) {
  const double f01 = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  const double f12 = (y[k + 2] - y[k + 1]) / (x[k + 2] - x[k + 1]);
  const double f23 = (y[k + 3] - y[k + 2]) / (x[k + 3] - x[k + 2]);
  return ((f23 - f12) / (x[k + 3] - x[k + 1]) - (f12 - f01) / (x[k + 2] - x[k])) / (x[k + 3] - x[k]);
}

// derivative at x_i of the quartic through i-2..i+2
double slope5(const double* x, const double* y, std::size_t i) {
  double slope = 0.0;
  for (std::size_t j = i - 2; j <= i + 2; ++j) {
    double dl = 0.0;
    if (j == i) {
      for (std::size_t q = i - 2; q <= i + 2; ++q)
        if (q != j) dl += 1.0 / (x[j] - x[q]);
    } else {
      double num = 1.0, den = 1.0;
      for (std::size_t q = i - 2; q <= i + 2; ++q) {
        if (q == j) continue;
        den *= x[j] - x[q];
        if (q != i) num *= x[i] - x[q];
      }
      dl = num / den;
    }
    slope += y[j] * dl;
  }
  return slope;
}

double value_of(const Cubic& p, double u) { return p[0] + u * (p[1] + u * (p[2] + u * p[3])); }
double slope_of(const Cubic& p, double u) { return p[1] + u * (2.0 * p[2] + 3.0 * u * p[3]); }

}  // namespace

TrackInterpolant::TrackInterpolant(std::vector<double> x, const std::vector<std::vector<double>>& channels) {
  const std::size_t n = x.size();
  if (n < 4) throw Error(fmt::format("TrackInterpolant: {} points, at least 4 are needed", n));
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(x[i + 1] > x[i])) throw Error(fmt::format("TrackInterpolant: abscissa {} does not increase", i + 1));
  if (channels.size() > 3) throw Error("TrackInterpolant: at most three channels");
  std::array<std::span<const double>, 3> y{};
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].size() != n)
      throw Error(fmt::format("TrackInterpolant: a channel has {} values for {} points", channels[c].size(), n));
    y[c] = channels[c];
  }
  fit(x, y, true, true);
}

void TrackInterpolant::fit(std::span<const double> xs, const std::array<std::span<const double>, 3>& ys,
                           bool file_start, bool file_end) {
  const std::size_t n = xs.size();
  x_.assign(xs.begin(), xs.end());
  file_start_ = file_start;
  file_end_ = file_end;
  const auto s = static_cast<std::size_t>(support);
  lo_ = file_start ? 0 : s;
  const std::size_t last = n >= 2 ? n - 2 : 0;  // last interval
  hi_ = file_end ? last + 1 : (n > s + 1 ? n - 1 - s : 0);
  if (hi_ < lo_ || n < 4) hi_ = lo_;
  if (n < 4) return;
  piece_.resize(n - 1);
  d3_.resize(n - 3);
  const double* x = x_.data();
  for (std::size_t c = 0; c < 3; ++c) {
    if (ys[c].empty()) {
      for (auto& p : piece_) p[c] = Piece{1e300, {}, {}};
      first_[c] = last_[c] = 0.0;
      continue;
    }
    const double* y = ys[c].data();
    first_[c] = y[0];
    last_[c] = y[n - 1];
    for (std::size_t k = 0; k + 3 < n; ++k) d3_[k] = std::fabs(third_difference(x, y, k));
    const auto d3 = [&](std::ptrdiff_t k) { return d3_[static_cast<std::size_t>(k)]; };
    const auto ni = static_cast<std::ptrdiff_t>(n);
    // kink at knot i (3 <= i <= n-4)
    const auto kink_at = [&](std::ptrdiff_t i) {
      if (i < 3 || i > ni - 4) return false;
      return std::min(d3(i - 2), d3(i - 1)) > k_kink * std::max(d3(i - 3), d3(i));
    };
    // kink inside interval j (3 <= j <= n-5), by the ratio test alone; the centred stencil
    // j-1..j+2 is left out: a kink halfway makes its four points a parabola
    const auto rough = [&](std::ptrdiff_t j) {
      if (j < 3 || j > ni - 5) return false;
      return std::min(d3(j - 2), d3(j)) > k_kink * std::max(d3(j - 3), d3(j + 1));
    };
    for (std::size_t q = lo_; q < hi_; ++q) {
      const auto qi = static_cast<std::ptrdiff_t>(q);
      const double h = x[q + 1] - x[q];
      Piece& p = piece_[q][c];
      p.xi = 1e300;
      // a kink inside: the one-sided cubics to their crossing
      if (rough(qi)) {
        const Cubic l = newton_cubic(x, y, q - 3, x[q]), r = newton_cubic(x, y, q + 1, x[q]);
        double a = 0.0, b = h;
        double ga = value_of(l, a) - value_of(r, a), gb = value_of(l, b) - value_of(r, b);
        if (ga * gb < 0.0) {
          for (int it = 0; it < 100 && b - a > 1e-15 * h; ++it) {
            const double m = 0.5 * (a + b), gm = value_of(l, m) - value_of(r, m);
            if ((gm < 0.0) == (ga < 0.0)) {
              a = m;
              ga = gm;
            } else {
              b = m;
            }
          }
          p.xi = a;  // the last point known on the left: a point at the crossing takes the right cubic
          p.a = l;
          p.b = r;
          continue;
        }
      }
      bool near_kink = false;
      for (std::ptrdiff_t i = qi - 1; i <= qi + 2 && !near_kink; ++i) near_kink = kink_at(i);
      for (std::ptrdiff_t j = qi - 2; j <= qi + 2 && !near_kink; ++j) near_kink = rough(j);
      const bool hermite = !near_kink && qi >= 2 && qi + 1 <= ni - 3;
      if (hermite) {
        const double y0 = y[q], y1 = y[q + 1], m0 = slope5(x, y, q), m1 = slope5(x, y, q + 1);
        const double d = (y1 - y0) / h;
        p.a = {y0, m0, (3.0 * d - 2.0 * m0 - m1) / h, (m0 + m1 - 2.0 * d) / (h * h)};
      } else {
        // ENO (hierarchical): from the interval, add the neighbour on the side of the
        // smaller |second difference|, then the one on the side of the smaller |third|
        const auto d2 = [&](std::ptrdiff_t k) {
          const auto u = static_cast<std::size_t>(k);
          return std::fabs(((y[u + 2] - y[u + 1]) / (x[u + 2] - x[u + 1]) - (y[u + 1] - y[u]) / (x[u + 1] - x[u])) /
                           (x[u + 2] - x[u]));
        };
        std::ptrdiff_t k = qi;  // first point of the stencil so far
        if (qi - 1 >= 0 && (qi + 2 > ni - 1 || d2(qi - 1) < d2(qi))) k = qi - 1;
        if (k - 1 >= 0 && (k + 3 > ni - 1 || d3(k - 1) < d3(k))) --k;
        k = std::clamp<std::ptrdiff_t>(k, 0, ni - 4);
        p.a = newton_cubic(x, y, static_cast<std::size_t>(k), x[q]);
      }
    }
  }
}

void TrackInterpolant::reserve(std::size_t n) {
  x_.reserve(n);
  piece_.reserve(n);
  d3_.reserve(n);
}

bool TrackInterpolant::covers(double lo, double hi) const {
  if (hi_ <= lo_) return false;
  return (file_start_ || lo >= x_[lo_]) && (file_end_ || hi <= x_[hi_]);
}

std::size_t TrackInterpolant::find(double xq, std::size_t hint) const {
  std::size_t q = std::clamp(hint, lo_, hi_ - 1);
  if (xq >= x_[q] && xq < x_[q + 1]) return q;
  if (q + 2 <= hi_ && xq >= x_[q + 1] && xq < x_[q + 2]) return q + 1;
  const auto it = std::upper_bound(x_.begin() + static_cast<std::ptrdiff_t>(lo_),
                                   x_.begin() + static_cast<std::ptrdiff_t>(hi_), xq);
  const auto j = static_cast<std::size_t>(it - x_.begin());
  return j == 0 ? 0 : std::clamp(j - 1, lo_, hi_ - 1);
}

void TrackInterpolant::evaluate(double xq, std::size_t& hint, double* value, double* slope) const {
  if (file_start_ && xq < x_.front()) {
    for (std::size_t c = 0; c < 3; ++c) value[c] = first_[c], slope[c] = 0.0;
    return;
  }
  if (file_end_ && xq > x_.back()) {
    for (std::size_t c = 0; c < 3; ++c) value[c] = last_[c], slope[c] = 0.0;
    return;
  }
  const std::size_t q = find(xq, hint);
  hint = q;
  const double u = xq - x_[q];
  for (std::size_t c = 0; c < 3; ++c) {
    const Piece& p = piece_[q][c];
    const Cubic& k = u >= p.xi ? p.b : p.a;  // on the kink itself: the forward side, as at a knot
    value[c] = value_of(k, u);
    slope[c] = slope_of(k, u);
  }
}

void TrackInterpolant::evaluate(std::size_t c, double xq, double& value, double& slope) const {
  std::size_t hint = lo_;
  double v[3], d[3];
  evaluate(xq, hint, v, d);
  value = v[c];
  slope = d[c];
}

}  // namespace frate
