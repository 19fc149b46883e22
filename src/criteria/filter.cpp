// Zero-phase Butterworth filters: the design from liquid-dsp (second-order sections),
// the forward-backward pass in double precision with SciPy's sosfiltfilt edge handling.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstring>
#include <memory>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <liquid/liquid.h>

#include "frate/criteria.hpp"

namespace frate::criteria {

std::string describe(const FilterSpec& f) {
  switch (f.kind) {
    case FilterSpec::Kind::none: return "none";
    case FilterSpec::Kind::lowpass: return fmt::format("low-pass {:g} Hz, order {}", f.high_Hz, f.order);
    case FilterSpec::Kind::bandpass:
      return fmt::format("band-pass {:g}-{:g} Hz, order {}", f.low_Hz, f.high_Hz, f.order);
  }
  return "none";
}

ZeroPhaseFilter::ZeroPhaseFilter(const FilterSpec& spec, double sample_rate_Hz) : fs_(sample_rate_Hz) {
  if (spec.kind == FilterSpec::Kind::none) return;
  if (!(sample_rate_Hz > 0.0) || !std::isfinite(sample_rate_Hz))
    throw ModelError(fmt::format("the sample rate must be positive, not {}", sample_rate_Hz));
  if (spec.order < 1 || spec.order > static_cast<int>(k_max_sections))
    throw ModelError(fmt::format("the filter order must be 1 to 10, not {}", spec.order));
  const double nyquist = 0.5 * sample_rate_Hz;
  auto check = [&](double f, const char* what) {
    if (!(f > 0.0) || !(f < nyquist))
      throw ModelError(fmt::format("the {} {:g} Hz is not inside (0, {:g} Hz), the Nyquist frequency 1/(2 DELTAT)",
                                   what, f, nyquist));
  };
  check(spec.high_Hz, spec.kind == FilterSpec::Kind::lowpass ? "cutoff" : "upper edge");

  // liquid-dsp wants frequencies in cycles per sample. Its band-pass is the digital
  // low-pass-to-band-pass transform with the prototype cutoff at the lower edge fc
  // and the centre f0 given by cos(2π f0) = cos(π(f1 + f2)) / cos(π(f2 - f1)).
  float fc = 0.0f, f0 = 0.0f;
  unsigned n_sos = 0;
  liquid_iirdes_bandtype band = LIQUID_IIRDES_LOWPASS;
  if (spec.kind == FilterSpec::Kind::lowpass) {
    fc = static_cast<float>(spec.high_Hz / sample_rate_Hz);
    n_sos = static_cast<unsigned>((spec.order + 1) / 2);
  } else {
    check(spec.low_Hz, "lower edge");
    if (!(spec.low_Hz < spec.high_Hz))
      throw ModelError(fmt::format("the band-pass lower edge {:g} Hz must be below the upper edge {:g} Hz",
                                   spec.low_Hz, spec.high_Hz));
    const double f1 = spec.low_Hz / sample_rate_Hz, f2 = spec.high_Hz / sample_rate_Hz;
    const double c = std::cos(std::numbers::pi * (f1 + f2)) / std::cos(std::numbers::pi * (f2 - f1));
    fc = static_cast<float>(f1);
    f0 = static_cast<float>(std::acos(std::clamp(c, -1.0, 1.0)) / (2.0 * std::numbers::pi));
    band = LIQUID_IIRDES_BANDPASS;
    n_sos = static_cast<unsigned>(spec.order);
  }
  std::vector<float> b(3 * n_sos + 3, 0.0f), a(3 * n_sos + 3, 0.0f);
  if (liquid_iirdes(LIQUID_IIRDES_BUTTER, band, LIQUID_IIRDES_SOS, static_cast<unsigned>(spec.order), fc, f0,
                    1.0f, 60.0f, b.data(), a.data()) != 0)
    throw ModelError(fmt::format("liquid-dsp could not design the filter ({})", describe(spec)));
  for (unsigned s = 0; s < n_sos; ++s) {
    const double a0 = a[3 * s];
    if (!(a0 != 0.0)) throw ModelError("liquid-dsp returned a section with a0 = 0");
    sos_.push_back({b[3 * s] / a0, b[3 * s + 1] / a0, b[3 * s + 2] / a0, a[3 * s + 1] / a0, a[3 * s + 2] / a0});
  }
  // liquid designs in float: put the pass-band gain back to exactly 1 in double, at
  // DC for a low-pass (each section), at the centre for a band-pass (the first section)
  if (spec.kind == FilterSpec::Kind::lowpass) {
    for (Biquad& q : sos_) {
      const double k = (1.0 + q.a1 + q.a2) / (q.b0 + q.b1 + q.b2);
      q.b0 *= k, q.b1 *= k, q.b2 *= k;
    }
  } else {
    const double k = 1.0 / gain(static_cast<double>(f0) * sample_rate_Hz);
    sos_.front().b0 *= k, sos_.front().b1 *= k, sos_.front().b2 *= k;
  }
  // the start-up of each pass must die out inside the reflection: at least two periods
  // of the lowest cutoff, and SciPy's 3 (2 sections + 1) samples
  const double f_low = spec.kind == FilterSpec::Kind::lowpass ? spec.high_Hz : spec.low_Hz;
  min_pad_ = static_cast<std::size_t>(std::ceil(2.0 * sample_rate_Hz / f_low));
}

double ZeroPhaseFilter::gain(double f_Hz) const {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * std::numbers::pi * f_Hz / fs_);  // z^-1
  std::complex<double> h = 1.0;
  for (const Biquad& q : sos_)
    h *= (q.b0 + q.b1 * z1 + q.b2 * z1 * z1) / (1.0 + q.a1 * z1 + q.a2 * z1 * z1);
  return std::abs(h);
}

// one forward pass of the cascade, transposed direct form II, each section started at
// its steady state for a constant input equal to x[0]
void ZeroPhaseFilter::pass(std::vector<double>& x) const {
  double level = x.front();
  for (const Biquad& q : sos_) {
    const double dc_den = 1.0 + q.a1 + q.a2;
    const double y_ss = std::fabs(dc_den) > 1e-300 ? level * (q.b0 + q.b1 + q.b2) / dc_den : 0.0;
    double z2 = q.b2 * level - q.a2 * y_ss;
    double z1 = q.b1 * level - q.a1 * y_ss + z2;
    for (double& v : x) {
      const double in = v;
      const double out = q.b0 * in + z1;
      z1 = q.b1 * in - q.a1 * out + z2;
      z2 = q.b2 * in - q.a2 * out;
      v = out;
    }
    level = y_ss;
  }
}

std::size_t ZeroPhaseFilter::pad(std::size_t n) const {
  // SciPy's padlen: 3 (2 sections + 1), less the first-order sections; or longer (min_pad_)
  std::size_t first_order = 0;
  for (const Biquad& q : sos_)
    if (q.b2 == 0.0 && q.a2 == 0.0) ++first_order;
  return std::min(n - 1, std::max(min_pad_, 3 * (2 * sos_.size() + 1 - first_order)));
}

std::vector<double> ZeroPhaseFilter::apply(std::span<const double> x) const {
  const std::size_t n = x.size();
  if (sos_.empty() || n < 2) return {x.begin(), x.end()};
  const std::size_t pad = this->pad(n);

  // odd reflection about each end: 2 x[0] - x[pad..1], x, 2 x[n-1] - x[n-2..n-1-pad]
  std::vector<double> e;
  e.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) e.push_back(2.0 * x[0] - x[i]);
  e.insert(e.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) e.push_back(2.0 * x[n - 1] - x[n - 1 - i]);

  pass(e);
  std::reverse(e.begin(), e.end());
  pass(e);
  std::reverse(e.begin(), e.end());
  return {e.begin() + static_cast<std::ptrdiff_t>(pad), e.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

namespace {

// four signals side by side, one per lane: g++ turns each operation on Lanes into the same
// double operation on every lane (two SSE2 instructions, or one AVX2: filtfilt_best()), so a
// lane gets what pass() gives
constexpr std::size_t k_lanes = 4;
using Lanes = double __attribute__((vector_size(k_lanes * sizeof(double))));

// pass() on the lanes of x (m samples of k_lanes values), from its end when Backward, with
// the S sections in one loop: section s + 1 takes section s's output of the same sample.
// The sections' recurrences and the lanes do not wait on one another, so the processor
// overlaps them; each is the multiply and add chain of pass(), operation for operation.
template <std::size_t S, bool Backward>
[[gnu::always_inline]] inline void pass_lanes(const std::array<double, 5>* sos, double* x, std::size_t m) {
  double b0[S], b1[S], b2[S], a1[S], a2[S];
  for (std::size_t s = 0; s < S; ++s) b0[s] = sos[s][0], b1[s] = sos[s][1], b2[s] = sos[s][2], a1[s] = sos[s][3], a2[s] = sos[s][4];
  auto at = [&](std::size_t i) { return x + k_lanes * (Backward ? m - 1 - i : i); };
  Lanes z1[S], z2[S], level;
  std::memcpy(&level, at(0), sizeof level);
  for (std::size_t s = 0; s < S; ++s) {
    const double dc_den = 1.0 + a1[s] + a2[s];
    const Lanes y_ss = std::fabs(dc_den) > 1e-300 ? level * (b0[s] + b1[s] + b2[s]) / dc_den : Lanes{};
    z2[s] = b2[s] * level - a2[s] * y_ss;
    z1[s] = b1[s] * level - a1[s] * y_ss + z2[s];
    level = y_ss;
  }
  for (std::size_t i = 0; i < m; ++i) {
    double* p = at(i);
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    for (std::size_t s = 0; s < S; ++s) {
      const Lanes out = b0[s] * v + z1[s];
      z1[s] = b1[s] * v - a1[s] * out + z2[s];
      z2[s] = b2[s] * v - a2[s] * out;
      v = out;
    }
    std::memcpy(p, &v, sizeof v);
  }
}

template <std::size_t S>
[[gnu::always_inline]] inline void filtfilt_lanes(const std::array<double, 5>* sos, double* x, std::size_t m) {
  pass_lanes<S, false>(sos, x, m);
  pass_lanes<S, true>(sos, x, m);
}

template <std::size_t... S>
[[gnu::always_inline]] inline void filtfilt_lanes(std::size_t sections, const std::array<double, 5>* sos, double* x,
                                                  std::size_t m, std::index_sequence<S...>) {
  ((sections == S + 1 ? filtfilt_lanes<S + 1>(sos, x, m) : void()), ...);
}

// the same code compiled twice: for any x86-64 (SSE2, a Lanes operation in two instructions)
// and, where the processor has it, for AVX2 (in one). AVX2 without FMA: each operation is still
// the one double multiply, add or subtract of pass(), so the numbers are the same bit for bit.
void filtfilt_lanes_sse2(std::size_t sections, const std::array<double, 5>* sos, double* x, std::size_t m) {
  filtfilt_lanes(sections, sos, x, m, std::make_index_sequence<ZeroPhaseFilter::k_max_sections>());
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx2")]] void filtfilt_lanes_avx2(std::size_t sections, const std::array<double, 5>* sos, double* x,
                                                 std::size_t m) {
  filtfilt_lanes(sections, sos, x, m, std::make_index_sequence<ZeroPhaseFilter::k_max_sections>());
}

void filtfilt_best(std::size_t sections, const std::array<double, 5>* sos, double* x, std::size_t m) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  (avx2 ? filtfilt_lanes_avx2 : filtfilt_lanes_sse2)(sections, sos, x, m);
}
#else
void filtfilt_best(std::size_t sections, const std::array<double, 5>* sos, double* x, std::size_t m) {
  filtfilt_lanes_sse2(sections, sos, x, m);
}
#endif

}  // namespace

std::vector<std::vector<double>> ZeroPhaseFilter::apply_all(std::span<const std::span<const double>> xs) const {
  std::vector<std::vector<double>> out;
  out.reserve(xs.size());
  const std::size_t n = xs.empty() ? 0 : xs.front().size();
  for (std::span<const double> x : xs)
    if (x.size() != n) throw ModelError(fmt::format("signals of {} and {} samples filtered together", n, x.size()));
  if (sos_.empty() || n < 2) {
    for (std::span<const double> x : xs) out.emplace_back(x.begin(), x.end());
    return out;
  }
  std::vector<std::array<double, 5>> sos;
  for (const Biquad& q : sos_) sos.push_back({q.b0, q.b1, q.b2, q.a1, q.a2});

  // apply()'s odd reflection about each end, sample by sample across the lanes; a lane
  // left over in the last group repeats its last signal
  const std::size_t pad = this->pad(n), m = n + 2 * pad;
  const std::unique_ptr<double[]> buffer(new double[k_lanes * m]);  // not zeroed: every sample is written
  double* const e = buffer.get();
  for (std::size_t g = 0; g < xs.size(); g += k_lanes) {
    for (std::size_t l = 0; l < k_lanes; ++l) {
      const std::span<const double> x = xs[std::min(g + l, xs.size() - 1)];
      double* lane = e + l;
      for (std::size_t i = pad; i >= 1; --i, lane += k_lanes) *lane = 2.0 * x[0] - x[i];
      for (std::size_t i = 0; i < n; ++i, lane += k_lanes) *lane = x[i];
      for (std::size_t i = 1; i <= pad; ++i, lane += k_lanes) *lane = 2.0 * x[n - 1] - x[n - 1 - i];
    }
    filtfilt_best(sos.size(), sos.data(), e, m);
    for (std::size_t l = 0; l < k_lanes && g + l < xs.size(); ++l) {
      std::vector<double>& y = out.emplace_back();
      y.reserve(n);
      const double* lane = e + k_lanes * pad + l;
      for (std::size_t i = 0; i < n; ++i) y.push_back(lane[k_lanes * i]);
    }
  }
  return out;
}

}  // namespace frate::criteria
