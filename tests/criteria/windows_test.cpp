// Sliding-window statistics against a brute force, and the windows' closed forms.

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "frate/criteria.hpp"

using namespace frate::criteria;

namespace {

Worst brute(const std::vector<double>& x, Stat s, std::size_t w) {
  w = std::min(std::max<std::size_t>(w, 1), x.size());
  Worst best{std::nan(""), 0};
  for (std::size_t a = 0; a + w <= x.size(); ++a) {
    double lo = x[a], hi = x[a], m = 0;
    for (std::size_t i = a; i < a + w; ++i) lo = std::min(lo, x[i]), hi = std::max(hi, x[i]), m += x[i];
    m /= static_cast<double>(w);
    double v2 = 0;
    for (std::size_t i = a; i < a + w; ++i) v2 += (x[i] - m) * (x[i] - m);
    double v = 0;
    bool better = false;
    switch (s) {
      case Stat::min: v = hi; better = std::isnan(best.value) || v < best.value; break;
      case Stat::max: v = lo; better = std::isnan(best.value) || v > best.value; break;
      case Stat::p2p: v = hi - lo; better = std::isnan(best.value) || v > best.value; break;
      case Stat::rms: v = std::sqrt(v2 / static_cast<double>(w)); better = std::isnan(best.value) || v > best.value; break;
    }
    if (better) best = {v, a};
  }
  return best;
}

}  // namespace

TEST(CriteriaWindows, MatchBruteForce) {
  std::mt19937 gen(7);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<double> x(600);
  for (double& v : x) v = nd(gen);
  for (Stat s : {Stat::min, Stat::max, Stat::p2p, Stat::rms})
    for (std::size_t w : {1u, 2u, 7u, 50u, 600u, 9999u}) {
      const Worst a = worst_in_windows(x, s, w), b = brute(x, s, w);
      EXPECT_NEAR(a.value, b.value, 1e-9) << stat_name(s) << " w=" << w;
      EXPECT_EQ(a.start, b.start) << stat_name(s) << " w=" << w;
    }
}

TEST(CriteriaWindows, MinIsTheLevelHeldOverTheWindow) {
  // a dip to 0 lasting 20 samples: held over 10 samples, not over 30
  std::vector<double> x(200, 1.0);
  for (std::size_t i = 80; i < 100; ++i) x[i] = 0.0;
  EXPECT_EQ(worst_in_windows(x, Stat::min, 10).value, 0.0);
  EXPECT_EQ(worst_in_windows(x, Stat::min, 10).start, 80u);
  EXPECT_EQ(worst_in_windows(x, Stat::min, 30).value, 1.0);
  // and a rise to 2 for the max
  for (std::size_t i = 80; i < 100; ++i) x[i] = 2.0;
  EXPECT_EQ(worst_in_windows(x, Stat::max, 20).value, 2.0);
  EXPECT_EQ(worst_in_windows(x, Stat::max, 21).value, 1.0);
}

TEST(CriteriaWindows, RmsRemovesTheWindowMean) {
  // 5 + sin over whole periods: RMS 1/sqrt(2) whatever the offset; p2p 2
  const double fs = 100.0, f = 2.0;
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 5.0 + std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs);
  EXPECT_NEAR(worst_in_windows(x, Stat::rms, 100).value, 1.0 / std::sqrt(2.0), 1e-9);
  // 25 samples per period: the sampled extremes are sin(0.48 pi) and its negative
  EXPECT_NEAR(worst_in_windows(x, Stat::p2p, 100).value, 2.0 * std::sin(0.48 * std::numbers::pi), 1e-12);
  // a constant has no RMS once its mean is removed
  EXPECT_NEAR(worst_in_windows(std::vector<double>(50, 1e6), Stat::rms, 10).value, 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(worst_in_windows(std::vector<double>{}, Stat::rms, 10).value));
}

TEST(CriteriaWindows, DistanceWindowAtTheRunSpeed) {
  // 5 ft at 20 mph (29.333 ft/s) is 0.17045 s: 34.09 steps of 0.005 s, 35 samples
  WindowSpec w;
  w.distance_ft = 5.0;
  EXPECT_NEAR(w.seconds(20.0 * 22.0 / 15.0), 5.0 / (20.0 * 22.0 / 15.0), 1e-12);
  EXPECT_EQ(w.samples(0.005, 20.0 * 22.0 / 15.0), 35u);
  EXPECT_EQ(w.samples(0.005, 40.0 * 22.0 / 15.0), 18u);  // 17.05 steps
  EXPECT_THROW((void)w.samples(0.005, 0.0), frate::ModelError);
  WindowSpec t;
  t.time_s = 1.0;
  EXPECT_EQ(t.samples(0.005, 0.0), 201u);
  EXPECT_EQ(WindowSpec{}.samples(0.005, 0.0), 1u);
  EXPECT_EQ(describe(w), "5 ft");
  EXPECT_EQ(describe(t), "1 s");
}
