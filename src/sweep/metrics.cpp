// The metrics of one case from its stored history (STARTM..STOPTM).

#include <algorithm>
#include <cmath>
#include <limits>

#include "frate/sweep.hpp"

namespace frate {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

double statistic(Statistic s, const std::vector<double>& v) {
  if (v.empty()) return k_nan;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  switch (s) {
    case Statistic::min: return *lo;
    case Statistic::max: return *hi;
    case Statistic::peak_to_peak: return *hi - *lo;
    case Statistic::peak: return std::max(std::fabs(*lo), std::fabs(*hi));
    case Statistic::rms: {
      double sum = 0.0;
      for (double x : v) sum += x * x;
      return std::sqrt(sum / static_cast<double>(v.size()));
    }
  }
  return k_nan;
}

}  // namespace

std::vector<std::string> study_channels(const Study& study) {
  std::vector<std::string> out;
  for (const MetricSpec& m : study.metrics)
    if (m.kind == MetricSpec::Kind::channel && std::find(out.begin(), out.end(), m.channel) == out.end())
      out.push_back(m.channel);
  return out;
}

std::vector<double> compute_metrics(const Study& study, const RunDigest& digest) {
  const std::vector<std::string> channels = study_channels(study);
  std::vector<double> out;
  out.reserve(study.metrics.size());
  std::size_t next_margin = 0;
  for (const MetricSpec& m : study.metrics) {
    switch (m.kind) {
      case MetricSpec::Kind::channel: {
        const auto k = static_cast<std::size_t>(std::find(channels.begin(), channels.end(), m.channel) - channels.begin());
        out.push_back(k < digest.channel_values.size() ? statistic(m.stat, digest.channel_values[k]) : k_nan);
        break;
      }
      case MetricSpec::Kind::separations:
        out.push_back(static_cast<double>(digest.separations));
        break;
      case MetricSpec::Kind::criterion:
        out.push_back(next_margin < digest.criteria_margins.size() ? digest.criteria_margins[next_margin] : k_nan);
        ++next_margin;
        break;
      case MetricSpec::Kind::min_wheel_load: {
        double r = k_nan;
        for (std::size_t w = 0; w < digest.wheel_loads.size() && w < digest.wheel_static.size(); ++w) {
          const double s = digest.wheel_static[w];
          if (!(s > 0.0)) continue;
          for (double f : digest.wheel_loads[w]) {
            const double x = f / s;
            if (std::isnan(r) || x < r) r = x;
          }
        }
        out.push_back(r);
        break;
      }
    }
  }
  return out;
}

}  // namespace frate
