// welch_psd: Hann-windowed, 50 % overlapped, one-sided, with FFTW3.

#include <cmath>
#include <mutex>

#include <fftw3.h>
#include <fmt/format.h>

#include "frate/dsp.hpp"
#include "frate/errors.hpp"
#include "track/fftw_plan.hpp"

namespace frate {

Spectrum welch_psd(std::span<const double> x, double sample_rate, std::size_t segment) {
  if (segment < 8 || segment > x.size() || !(sample_rate > 0.0))
    throw Error(fmt::format("welch_psd: segment {} must be 8..{} (the signal's length) and the rate > 0, not {:g}",
                            segment, x.size(), sample_rate));
  constexpr double two_pi = 6.283185307179586;
  const std::size_t n = segment, bins = n / 2 + 1, hop = n / 2;
  std::vector<double> w(n);
  double w2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    w[j] = 0.5 * (1.0 - std::cos(two_pi * static_cast<double>(j) / static_cast<double>(n)));
    w2 += w[j] * w[j];
  }
  detail::FftwBuffer<double> in(n);
  detail::FftwBuffer<fftw_complex> out(bins);
  fftw_plan plan = nullptr;
  {
    const std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(), out.data(), FFTW_ESTIMATE);
  }
  if (plan == nullptr) throw Error("welch_psd: FFTW could not plan the transform");

  Spectrum s;
  s.df = sample_rate / static_cast<double>(n);
  s.frequency.resize(bins);
  s.density.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) s.frequency[k] = s.df * static_cast<double>(k);
  for (std::size_t start = 0; start + n <= x.size(); start += hop) {
    double mean = 0.0;
    for (std::size_t j = 0; j < n; ++j) mean += x[start + j];
    mean /= static_cast<double>(n);
    for (std::size_t j = 0; j < n; ++j) in.data()[j] = (x[start + j] - mean) * w[j];
    fftw_execute(plan);
    for (std::size_t k = 0; k < bins; ++k) {
      const double re = out.data()[k][0], im = out.data()[k][1];
      s.density[k] += re * re + im * im;
    }
    ++s.segments;
  }
  {
    const std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  const double scale = 1.0 / (sample_rate * w2 * static_cast<double>(s.segments));
  for (std::size_t k = 0; k < bins; ++k) {
    const bool edge = k == 0 || (n % 2 == 0 && k == bins - 1);
    s.density[k] *= scale * (edge ? 1.0 : 2.0);
  }
  return s;
}

}  // namespace frate
