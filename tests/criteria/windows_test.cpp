// Sliding-window statistics against a brute force, and the windows' closed forms.

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "frate/criteria.hpp"
#include "frate/errors.hpp"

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

// ---- distance windows on a speed ramp (EXCIT TACCEL) ---------------------------------

namespace {

// the brute force over windows of varying length: the window at i is [i, i + len[i]),
// judged only when it ends inside the signal
Worst brute_var(const std::vector<double>& x, Stat s, const std::vector<std::size_t>& len) {
  Worst best{std::nan(""), 0};
  for (std::size_t a = 0; a < x.size(); ++a) {
    if (len[a] > x.size() - a) continue;
    const std::vector<double> w(x.begin() + static_cast<std::ptrdiff_t>(a),
                                x.begin() + static_cast<std::ptrdiff_t>(a + len[a]));
    const Worst one = brute(w, s, w.size());
    const bool better = std::isnan(best.value) || (s == Stat::min ? one.value < best.value : one.value > best.value);
    if (better) best = {one.value, a};
  }
  return best;
}

}  // namespace

TEST(CriteriaWindows, RampWindowIsTheClosedFormQuadraticRoot) {
  // 5 ft from t = 2.5 s at V = 20 + 4t ft/s: V(2.5) = 30 ft/s, 30τ + 2τ² = 5,
  // τ = (-30 + sqrt(900 + 40)) / 4
  const WindowSpec w{0.0, 5.0};
  const double tau = (-30.0 + std::sqrt(940.0)) / 4.0;
  EXPECT_NEAR(w.seconds_at(2.5, 20.0, 4.0), tau, 1e-14);
  EXPECT_NEAR(30.0 * tau + 2.0 * tau * tau, 5.0, 1e-12);  // the distance it covers
  EXPECT_LT(tau, 5.0 / 30.0);                              // shorter than at constant speed
  // no ramp: D / V; from rest: sqrt(2D/a)
  EXPECT_DOUBLE_EQ(w.seconds_at(7.0, 25.0, 0.0), 0.2);
  EXPECT_NEAR(w.seconds_at(0.0, 0.0 + 1e-300, 10.0), 1.0, 1e-12);  // sqrt(2·5/10)
  // braking: 2 ft/s at -0.5 ft/s² stops after 4 ft, before 5 ft: an endless window
  EXPECT_TRUE(std::isinf(w.seconds_at(0.0, 2.0, -0.5)));
  EXPECT_EQ(w.samples_at(0.0, 0.005, 2.0, -0.5), std::numeric_limits<std::size_t>::max());
  // braking that still covers it: 10 ft/s at -5 ft/s², 10τ - 2.5τ² = 5, τ = (10 - sqrt(50)) / 5
  EXPECT_NEAR(w.seconds_at(0.0, 10.0, -5.0), (10.0 - std::sqrt(50.0)) / 5.0, 1e-14);
  // samples at 5 ms: round(τ/dt) + 1
  EXPECT_EQ(w.samples_at(2.5, 0.005, 20.0, 4.0), static_cast<std::size_t>(std::llround(tau / 0.005)) + 1);
  // a time window does not depend on the speed
  EXPECT_DOUBLE_EQ((WindowSpec{1.5, 0.0}).seconds_at(3.0, 10.0, 2.0), 1.5);
  EXPECT_THROW((void)w.seconds_at(3.0, 10.0, -5.0), frate::ModelError);  // V(3) = -5 ft/s
}

TEST(CriteriaWindows, VaryingWindowsMatchBruteForce) {
  std::mt19937 gen(11);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<double> x(500);
  for (double& v : x) v = nd(gen);
  // 20 ft at 10 ft/s speeding up at 30 ft/s², dt = 5 ms: windows from 175 samples down to 46
  const WindowSpec w{0.0, 20.0};
  std::vector<std::size_t> len(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) len[i] = w.samples_at(0.005 * static_cast<double>(i), 0.005, 10.0, 30.0);
  EXPECT_GT(len.front(), 150u);
  EXPECT_LT(len.back(), 50u);
  for (Stat s : {Stat::min, Stat::max, Stat::p2p, Stat::rms}) {
    const Worst a = worst_in_windows(x, s, len), b = brute_var(x, s, len);
    EXPECT_NEAR(a.value, b.value, 1e-9) << stat_name(s);
    EXPECT_EQ(a.start, b.start) << stat_name(s);
  }
  // equal lengths are the fixed window's answer
  const std::vector<std::size_t> fixed(x.size(), 37);
  for (Stat s : {Stat::min, Stat::max, Stat::p2p, Stat::rms}) {
    EXPECT_NEAR(worst_in_windows(x, s, fixed).value, worst_in_windows(x, s, 37).value, 1e-9) << stat_name(s);
    EXPECT_EQ(worst_in_windows(x, s, fixed).start, worst_in_windows(x, s, 37).start) << stat_name(s);
  }
  // a window longer than the signal everywhere: the whole signal
  const std::vector<std::size_t> endless(x.size(), std::numeric_limits<std::size_t>::max());
  EXPECT_NEAR(worst_in_windows(x, Stat::p2p, endless).value, worst_in_windows(x, Stat::p2p, 9999).value, 0.0);
  // an end that moves back, and a length table of the wrong size
  std::vector<std::size_t> back(x.size(), 10);
  back[100] = 3;
  EXPECT_THROW((void)worst_in_windows(x, Stat::max, back), frate::ModelError);
  EXPECT_THROW((void)worst_in_windows(x, Stat::max, std::vector<std::size_t>(3, 1)), frate::ModelError);
}

TEST(CriteriaWindows, WindowValuesAreEveryWindowsStatistic) {
  // the series a criterion's picture draws: one value per window start, each the brute
  // force of its window, and worst_in_windows() the worst of them
  std::mt19937 gen(5);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<double> x(300);
  for (double& v : x) v = nd(gen);
  for (Stat s : {Stat::min, Stat::max, Stat::p2p, Stat::rms}) {
    const std::vector<double> v = window_values(x, s, 25);
    ASSERT_EQ(v.size(), 276u) << stat_name(s);
    for (std::size_t a : {0u, 1u, 137u, 275u}) {
      const std::vector<double> one(x.begin() + static_cast<std::ptrdiff_t>(a),
                                    x.begin() + static_cast<std::ptrdiff_t>(a + 25));
      EXPECT_NEAR(v[a], brute(one, s, 25).value, 1e-9) << stat_name(s) << " at " << a;
    }
    const Worst w = worst_of(v, s);
    EXPECT_EQ(w.value, worst_in_windows(x, s, 25).value) << stat_name(s);
    EXPECT_EQ(w.start, worst_in_windows(x, s, 25).start) << stat_name(s);
  }
  // varying lengths: a value per window that ends inside the signal
  std::vector<std::size_t> len(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) len[i] = 40 - std::min<std::size_t>(i / 10, 20);
  const std::vector<double> vv = window_values(x, Stat::p2p, len);
  std::size_t fits = 0;
  while (fits < x.size() && len[fits] <= x.size() - fits) ++fits;
  EXPECT_EQ(vv.size(), fits);
  EXPECT_EQ(worst_of(vv, Stat::p2p).value, brute_var(x, Stat::p2p, len).value);
  EXPECT_TRUE(std::isnan(worst_of({}, Stat::max).value));
}
