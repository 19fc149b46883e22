// TrackInterpolant: exact on cubics, fourth order on smooth curves, bounded outside; a kink
// kept where the data has one, and a window of the data giving the same cubic as the whole.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

namespace frate {
namespace {

double cubic(double x) { return 0.3 - 1.2 * x + 0.05 * x * x - 0.002 * x * x * x; }
double cubic_slope(double x) { return -1.2 + 0.1 * x - 0.006 * x * x; }

TEST(TrackInterpolant, ReproducesACubicExactlyOnAnIrregularGrid) {
  std::mt19937_64 rng(7);
  std::vector<double> x{0.0};
  for (int i = 0; i < 60; ++i) x.push_back(x.back() + 0.5 + static_cast<double>(rng() % 1000) / 1000.0);
  std::vector<double> y;
  for (double v : x) y.push_back(cubic(v));
  const TrackInterpolant s(x, {y});
  for (double q = 0.01; q < x.back(); q += 0.173) {
    double v = 0, d = 0;
    s.evaluate(0, q, v, d);
    EXPECT_NEAR(v, cubic(q), 1e-10 * (1 + std::fabs(cubic(q)))) << q;
    EXPECT_NEAR(d, cubic_slope(q), 1e-10) << q;
  }
}

TEST(TrackInterpolant, ReproducesACubicOnAUniformGrid) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(-3.0 + 0.25 * i);
    y.push_back(cubic(x.back()));
  }
  const TrackInterpolant s(x, {y});
  for (double q = -3.0; q <= 7.0; q += 0.0625) {  // knots included
    double v = 0, d = 0;
    s.evaluate(0, q, v, d);
    EXPECT_NEAR(v, cubic(q), 1e-12) << q;
    EXPECT_NEAR(d, cubic_slope(q), 1e-11) << q;
  }
}

// max error of the spline of sin(2πx/λ) sampled at h
std::array<double, 2> sine_error(double h) {
  const double lambda = 10.0, k = 2.0 * 3.141592653589793 / lambda;
  std::vector<double> x, y;
  for (int i = 0; i * h <= 50.0 + 1e-12; ++i) {
    x.push_back(i * h);
    y.push_back(std::sin(k * x.back()));
  }
  const TrackInterpolant s(x, {y});
  double ev = 0, ed = 0;
  for (double q = 0.0; q <= 50.0; q += 0.01) {
    double v = 0, d = 0;
    s.evaluate(0, q, v, d);
    ev = std::max(ev, std::fabs(v - std::sin(k * q)));
    ed = std::max(ed, std::fabs(d - k * std::cos(k * q)));
  }
  return {ev, ed};
}

TEST(TrackInterpolant, FollowsASineToFourthOrder) {
  const auto coarse = sine_error(0.5), fine = sine_error(0.25);
  // 20 samples per wavelength; largest in the end intervals, where the cubic is the one
  // through the four end samples (the C2 spline this replaced reached 2e-4 and 2.5e-3)
  EXPECT_LT(coarse[0], 3e-4);
  EXPECT_LT(coarse[1], 3.5e-3);  // of a slope amplitude 0.63
  // halving h divides the value error by about 2^4 and the slope error by about 2^3
  EXPECT_GT(coarse[0] / fine[0], 12.0);
  EXPECT_GT(coarse[1] / fine[1], 6.0);
}

TEST(TrackInterpolant, HoldsTheEndsOutsideAndChecksItsInput) {
  const TrackInterpolant s({0.0, 1.0, 2.0, 3.0}, {{1.0, 2.0, 0.0, 5.0}});
  double v = 0, d = 1;
  s.evaluate(0, -4.0, v, d);
  EXPECT_EQ(v, 1.0);
  EXPECT_EQ(d, 0.0);
  s.evaluate(0, 9.0, v, d);
  EXPECT_EQ(v, 5.0);
  s.evaluate(0, 2.0, v, d);
  EXPECT_DOUBLE_EQ(v, 0.0);  // interpolates
  EXPECT_THROW(TrackInterpolant({0.0, 1.0, 1.0, 2.0}, {{1.0, 2.0, 3.0, 4.0}}), Error);
  EXPECT_THROW(TrackInterpolant({0.0, 1.0, 2.0}, {{1.0, 2.0, 3.0}}), Error);
  EXPECT_THROW(TrackInterpolant({0.0, 1.0, 2.0, 3.0}, {{1.0}}), Error);
}


// |sin(π(x - c)/L)|: a rectified sine, a kink every L
double rectified(double x, double c, double L) { return std::fabs(std::sin(3.141592653589793 * (x - c) / L)); }

TEST(TrackInterpolant, KeepsAKinkOnAKnotAndBetweenKnots) {
  const double L = 39.0, h = 1.0;
  for (double c : {0.0, 19.5, 10.3, 10.9}) {  // kinks on the knots, halfway, off-centre
    std::vector<double> x, y;
    for (int i = 0; i <= 200; ++i) {
      x.push_back(i * h);
      y.push_back(rectified(x.back(), c, L));
    }
    const TrackInterpolant s(x, {y});
    double ev = 0.0, ed = 0.0;
    for (double q = 3.0; q <= 197.0; q += 0.01) {  // the end intervals are one-sided cubics
      double v = 0, d = 0;
      s.evaluate(0, q, v, d);
      ev = std::max(ev, std::fabs(v - rectified(q, c, L)));
      // the slope is two-valued at a kink: compare away from it
      const double to_kink = std::fabs(std::remainder(q - c, L));
      if (to_kink > 1e-6) {
        const double exact = 3.141592653589793 / L * std::cos(3.141592653589793 * (q - c) / L) *
                             (std::sin(3.141592653589793 * (q - c) / L) >= 0 ? 1.0 : -1.0);
        ed = std::max(ed, std::fabs(d - exact));
      }
    }
    // a smooth interpolant rounds the cusp: an error of about slope jump × h / 8 = 2e-2;
    // here the one-sided cubics extended up to 0.9 h to their crossing: 5e-6 at c = 10.9
    EXPECT_LT(ev, 1e-5) << c;
    EXPECT_LT(ed, 2e-4) << c;  // of slopes ±0.08
  }
}

TEST(TrackInterpolant, AWindowGivesTheSameCubicsAsTheWhole) {
  std::mt19937_64 rng(11);
  std::vector<double> x{0.0};
  for (int i = 0; i < 3000; ++i) x.push_back(x.back() + 0.8 + static_cast<double>(rng() % 400) / 1000.0);
  std::vector<std::vector<double>> y(3);
  for (double v : x) {
    y[0].push_back(0.3 * std::sin(v / 17.0) + 0.25 * rectified(v, 3.0, 39.0));
    y[1].push_back(static_cast<double>(rng() % 1000) / 1000.0);  // noise
    y[2].push_back(0.2 * std::cos(v / 50.0));
  }
  const TrackInterpolant whole(x, y);
  const std::size_t sup = TrackInterpolant::support;
  for (const auto& ab : {std::pair<std::size_t, std::size_t>{0, 700}, {500, 1400}, {1390, 3001}, {37, 80}}) {
    const std::size_t a = ab.first, b = ab.second;  // window [a, b) of the samples
    TrackInterpolant w;
    const auto span = [&](const std::vector<double>& v) { return std::span<const double>(v).subspan(a, b - a); };
    w.fit(span(x), {span(y[0]), span(y[1]), span(y[2])}, a == 0, b == x.size());
    const double lo = a == 0 ? x.front() - 5.0 : x[a + sup], hi = b == x.size() ? x.back() + 5.0 : x[b - 1 - sup];
    ASSERT_TRUE(w.covers(lo, hi));
    if (a > 0) {
      EXPECT_FALSE(w.covers(x[a + sup - 1], hi));
    }
    if (b < x.size()) {
      EXPECT_FALSE(w.covers(lo, x[b - sup] + 1e-9));
    }
    std::size_t hw = 0, hv = 0;
    for (double q = lo; q <= hi; q += 0.0137) {
      double v1[3], d1[3], v2[3], d2[3];
      whole.evaluate(q, hw, v1, d1);
      w.evaluate(q, hv, v2, d2);
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(v1[c], v2[c]) << q;
        ASSERT_EQ(d1[c], d2[c]) << q;
      }
    }
  }
}

}  // namespace
}  // namespace frate
