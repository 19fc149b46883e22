// CubicSpline: exact on cubics, fourth order on smooth curves, bounded outside.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

namespace frate {
namespace {

double cubic(double x) { return 0.3 - 1.2 * x + 0.05 * x * x - 0.002 * x * x * x; }
double cubic_slope(double x) { return -1.2 + 0.1 * x - 0.006 * x * x; }

TEST(TrackSpline, ReproducesACubicExactlyOnAnIrregularGrid) {
  std::mt19937_64 rng(7);
  std::vector<double> x{0.0};
  for (int i = 0; i < 60; ++i) x.push_back(x.back() + 0.5 + static_cast<double>(rng() % 1000) / 1000.0);
  std::vector<double> y;
  for (double v : x) y.push_back(cubic(v));
  const CubicSpline s(x, {y});
  for (double q = 0.01; q < x.back(); q += 0.173) {
    double v = 0, d = 0;
    s.evaluate(0, q, v, d);
    EXPECT_NEAR(v, cubic(q), 1e-10 * (1 + std::fabs(cubic(q)))) << q;
    EXPECT_NEAR(d, cubic_slope(q), 1e-10) << q;
  }
}

TEST(TrackSpline, ReproducesACubicOnAUniformGrid) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(-3.0 + 0.25 * i);
    y.push_back(cubic(x.back()));
  }
  const CubicSpline s(x, {y});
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
  const CubicSpline s(x, {y});
  double ev = 0, ed = 0;
  for (double q = 0.0; q <= 50.0; q += 0.01) {
    double v = 0, d = 0;
    s.evaluate(0, q, v, d);
    ev = std::max(ev, std::fabs(v - std::sin(k * q)));
    ed = std::max(ed, std::fabs(d - k * std::cos(k * q)));
  }
  return {ev, ed};
}

TEST(TrackSpline, FollowsASineToFourthOrder) {
  const auto coarse = sine_error(0.5), fine = sine_error(0.25);
  EXPECT_LT(coarse[0], 2e-4);  // 20 samples per wavelength
  EXPECT_LT(coarse[1], 2.5e-3);  // of a slope amplitude 0.63: largest at the ends
  // halving h divides the value error by about 2^4 and the slope error by about 2^3
  EXPECT_GT(coarse[0] / fine[0], 12.0);
  EXPECT_GT(coarse[1] / fine[1], 6.0);
}

TEST(TrackSpline, HoldsTheEndsOutsideAndChecksItsInput) {
  const CubicSpline s({0.0, 1.0, 2.0, 3.0}, {{1.0, 2.0, 0.0, 5.0}});
  double v = 0, d = 1;
  s.evaluate(0, -4.0, v, d);
  EXPECT_EQ(v, 1.0);
  EXPECT_EQ(d, 0.0);
  s.evaluate(0, 9.0, v, d);
  EXPECT_EQ(v, 5.0);
  s.evaluate(0, 2.0, v, d);
  EXPECT_DOUBLE_EQ(v, 0.0);  // interpolates
  EXPECT_THROW(CubicSpline({0.0, 1.0, 1.0}, {{1.0, 2.0, 3.0}}), Error);
  EXPECT_THROW(CubicSpline({0.0}, {{1.0}}), Error);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {{1.0}}), Error);
}

}  // namespace
}  // namespace frate
