// Sliding-window statistics in O(n): monotonic deques for the window's min and max,
// running sums (about the signal's mean, against cancellation) for the RMS.

#include <cmath>
#include <deque>
#include <limits>

#include <fmt/format.h>

#include "frate/criteria.hpp"

namespace frate::criteria {

std::string_view stat_name(Stat s) {
  switch (s) {
    case Stat::min: return "min";
    case Stat::max: return "max";
    case Stat::p2p: return "p2p";
    case Stat::rms: return "rms";
  }
  return "max";
}

double WindowSpec::seconds(double speed_ft_per_s) const {
  if (distance_ft > 0.0) {
    if (!(speed_ft_per_s > 0.0))
      throw ModelError(fmt::format("a window of {:g} ft needs the run's speed", distance_ft));
    return distance_ft / speed_ft_per_s;
  }
  return time_s;
}

std::size_t WindowSpec::samples(double dt_s, double speed_ft_per_s) const {
  const double t = seconds(speed_ft_per_s);
  if (!(t > 0.0) || !(dt_s > 0.0)) return 1;
  return static_cast<std::size_t>(std::llround(t / dt_s)) + 1;
}

std::string describe(const WindowSpec& w) {
  if (w.distance_ft > 0.0) return fmt::format("{:g} ft", w.distance_ft);
  if (w.time_s > 0.0) return fmt::format("{:g} s", w.time_s);
  return "instant";
}

Worst worst_in_windows(std::span<const double> x, Stat stat, std::size_t window) {
  const std::size_t n = x.size();
  Worst best{std::numeric_limits<double>::quiet_NaN(), 0};
  if (n == 0) return best;
  const std::size_t w = std::min(std::max<std::size_t>(window, 1), n);

  if (stat == Stat::rms) {
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(n);
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = x[i] - mean;
      s1 += d;
      s2 += d * d;
      if (i >= w) {
        const double o = x[i - w] - mean;
        s1 -= o;
        s2 -= o * o;
      }
      // the sums afresh once per window length, so round-off does not accumulate (O(n) in all)
      if (i + 1 >= w && (i + 1 - w) % w == 0) {
        s1 = s2 = 0.0;
        for (std::size_t j = i + 1 - w; j <= i; ++j) {
          const double e = x[j] - mean;
          s1 += e;
          s2 += e * e;
        }
      }
      if (i + 1 >= w) {
        const double m = s1 / static_cast<double>(w);
        const double r = std::sqrt(std::max(0.0, s2 / static_cast<double>(w) - m * m));
        if (std::isnan(best.value) || r > best.value) best = {r, i + 1 - w};
      }
    }
    return best;
  }

  // monotonic deques of indices: front is the window's max (hi) / min (lo)
  std::deque<std::size_t> hi, lo;
  for (std::size_t i = 0; i < n; ++i) {
    while (!hi.empty() && x[hi.back()] <= x[i]) hi.pop_back();
    hi.push_back(i);
    while (!lo.empty() && x[lo.back()] >= x[i]) lo.pop_back();
    lo.push_back(i);
    if (i + 1 < w) continue;
    const std::size_t start = i + 1 - w;
    while (hi.front() < start) hi.pop_front();
    while (lo.front() < start) lo.pop_front();
    const double wmax = x[hi.front()], wmin = x[lo.front()];
    double v = 0.0;
    bool better = false;
    switch (stat) {
      case Stat::min: v = wmax; better = std::isnan(best.value) || v < best.value; break;
      case Stat::max: v = wmin; better = std::isnan(best.value) || v > best.value; break;
      case Stat::p2p: v = wmax - wmin; better = std::isnan(best.value) || v > best.value; break;
      case Stat::rms: break;
    }
    if (better) best = {v, start};
  }
  return best;
}

}  // namespace frate::criteria
