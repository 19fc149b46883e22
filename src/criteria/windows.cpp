// Sliding-window statistics in O(n): monotonic deques for the window's min and max,
// running sums (about the signal's mean, against cancellation) for the RMS.

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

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

double WindowSpec::seconds_at(double t_s, double v0_ft_per_s, double accel_ft_per_s2) const {
  if (!(distance_ft > 0.0)) return time_s;
  const double v = v0_ft_per_s + accel_ft_per_s2 * t_s;  // the speed at the window's start
  if (!(v > 0.0))
    throw ModelError(fmt::format("a window of {:g} ft needs a positive speed, not {:g} ft/s at t = {:g} s",
                                 distance_ft, v, t_s));
  const double disc = v * v + 2.0 * accel_ft_per_s2 * distance_ft;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();  // stops before it has gone D
  // V·τ + a·τ²/2 = D, in the form without cancellation for small a
  return 2.0 * distance_ft / (v + std::sqrt(disc));
}

std::size_t WindowSpec::samples_at(double t_s, double dt_s, double v0_ft_per_s, double accel_ft_per_s2) const {
  const double t = seconds_at(t_s, v0_ft_per_s, accel_ft_per_s2);
  if (!(t > 0.0) || !(dt_s > 0.0)) return 1;
  if (!std::isfinite(t) || t / dt_s > 1e18) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::llround(t / dt_s)) + 1;
}

std::string describe(const WindowSpec& w) {
  if (w.distance_ft > 0.0) return fmt::format("{:g} ft", w.distance_ft);
  if (w.time_s > 0.0) return fmt::format("{:g} s", w.time_s);
  return "instant";
}

namespace {

// a window's value from its max and min: the level held over it (min, max) or its p2p
double held_value(Stat stat, double wmax, double wmin) {
  switch (stat) {
    case Stat::min: return wmax;
    case Stat::max: return wmin;
    case Stat::p2p: return wmax - wmin;
    case Stat::rms: break;
  }
  return wmax - wmin;
}

// A deque of sample indices in one array: each index enters once, so n slots hold
// every push and neither end ever wraps (std::deque's blocks cost more than the scan)
class IndexDeque {
 public:
  explicit IndexDeque(std::size_t n) : i_(new std::size_t[n]) {}  // not zeroed: written before read
  bool empty() const { return head_ == tail_; }
  std::size_t front() const { return i_[head_]; }
  std::size_t back() const { return i_[tail_ - 1]; }
  void push_back(std::size_t k) { i_[tail_++] = k; }
  void pop_back() { --tail_; }
  void pop_front() { ++head_; }

 private:
  std::unique_ptr<std::size_t[]> i_;
  std::size_t head_ = 0, tail_ = 0;
};

// held_value() of each window [i, end_of(i)) of x that ends inside it, into out: monotonic
// deques of indices, front the window's max (hi) / min (lo); only the one the statistic
// reads (min reads the max, max the min, p2p both)
template <bool Hi, bool Lo, class EndOf>
void extrema(std::span<const double> x, Stat stat, EndOf end_of, std::vector<double>& out) {
  const std::size_t n = x.size();
  IndexDeque hi(Hi ? n : 0), lo(Lo ? n : 0);
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t e = end_of(i);
    if (e > n) break;
    for (; next < e; ++next) {
      if constexpr (Hi) {
        while (!hi.empty() && x[hi.back()] <= x[next]) hi.pop_back();
        hi.push_back(next);
      }
      if constexpr (Lo) {
        while (!lo.empty() && x[lo.back()] >= x[next]) lo.pop_back();
        lo.push_back(next);
      }
    }
    double wmax = 0.0, wmin = 0.0;
    if constexpr (Hi) {
      while (hi.front() < i) hi.pop_front();
      wmax = x[hi.front()];
    }
    if constexpr (Lo) {
      while (lo.front() < i) lo.pop_front();
      wmin = x[lo.front()];
    }
    out.push_back(held_value(stat, wmax, wmin));
  }
}

}  // namespace

Worst worst_of(std::span<const double> values, Stat stat) {
  Worst best{std::numeric_limits<double>::quiet_NaN(), 0};
  std::size_t i = 0;
  while (i < values.size() && std::isnan(best.value)) best = {values[i], i}, ++i;  // the first number
  if (stat == Stat::min) {
    for (; i < values.size(); ++i)
      if (values[i] < best.value) best = {values[i], i};
  } else {
    for (; i < values.size(); ++i)
      if (values[i] > best.value) best = {values[i], i};
  }
  return best;
}

std::vector<double> window_values(std::span<const double> x, Stat stat, std::size_t window) {
  const std::size_t n = x.size();
  std::vector<double> out;
  if (n == 0) return out;
  const std::size_t w = std::min(std::max<std::size_t>(window, 1), n);
  out.reserve(n - w + 1);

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
        out.push_back(std::sqrt(std::max(0.0, s2 / static_cast<double>(w) - m * m)));
      }
    }
    return out;
  }

  switch (stat) {
    case Stat::min: extrema<true, false>(x, stat, [w](std::size_t i) { return i + w; }, out); break;
    case Stat::max: extrema<false, true>(x, stat, [w](std::size_t i) { return i + w; }, out); break;
    default: extrema<true, true>(x, stat, [w](std::size_t i) { return i + w; }, out); break;
  }
  return out;
}

Worst worst_in_windows(std::span<const double> x, Stat stat, std::size_t window) {
  return worst_of(window_values(x, stat, window), stat);
}

}  // namespace frate::criteria

namespace frate::criteria {

std::vector<double> window_values(std::span<const double> x, Stat stat, std::span<const std::size_t> lengths) {
  const std::size_t n = x.size();
  if (lengths.size() != n)
    throw ModelError(fmt::format("{} window lengths for a signal of {} samples", lengths.size(), n));
  std::vector<double> out;
  if (n == 0) return out;
  // the end (one past the last sample) of the window that starts at i
  auto end_of = [&](std::size_t i) {
    const std::size_t len = std::max<std::size_t>(lengths[i], 1);
    return len > n - i ? n + 1 : i + len;  // n + 1: runs past the signal
  };
  for (std::size_t i = 1; i < n; ++i)
    if (end_of(i) < end_of(i - 1) && end_of(i) <= n)
      throw ModelError(fmt::format("the window that starts at sample {} ends before the one at {}", i, i - 1));
  if (end_of(0) > n) return window_values(x, stat, n);  // no window fits: the whole signal
  out.reserve(n);

  if (stat == Stat::rms) {
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(n);
    double s1 = 0.0, s2 = 0.0;
    std::size_t lo = 0, hi = 0, dropped = 0;  // the sums hold [lo, hi)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t e = end_of(i);
      if (e > n) break;
      for (; hi < e; ++hi) {
        const double d = x[hi] - mean;
        s1 += d, s2 += d * d;
      }
      for (; lo < i; ++lo, ++dropped) {
        const double d = x[lo] - mean;
        s1 -= d, s2 -= d * d;
      }
      const std::size_t w = hi - lo;
      // the sums afresh once the start has moved a window length, so round-off does not build up
      if (dropped >= w) {
        s1 = s2 = 0.0;
        for (std::size_t j = lo; j < hi; ++j) {
          const double d = x[j] - mean;
          s1 += d, s2 += d * d;
        }
        dropped = 0;
      }
      const double m = s1 / static_cast<double>(w);
      out.push_back(std::sqrt(std::max(0.0, s2 / static_cast<double>(w) - m * m)));
    }
    return out;
  }

  switch (stat) {
    case Stat::min: extrema<true, false>(x, stat, end_of, out); break;
    case Stat::max: extrema<false, true>(x, stat, end_of, out); break;
    default: extrema<true, true>(x, stat, end_of, out); break;
  }
  return out;
}

Worst worst_in_windows(std::span<const double> x, Stat stat, std::span<const std::size_t> lengths) {
  return worst_of(window_values(x, stat, lengths), stat);
}

}  // namespace frate::criteria
