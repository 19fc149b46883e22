#pragma once
// Spectra of sampled signals.

#include <span>
#include <vector>

namespace frate {

/// A one-sided power spectral density.
struct Spectrum {
  std::vector<double> frequency;  // cycles per unit of the sampling variable (Hz for time, 1/ft for distance)
  std::vector<double> density;    // x² per (cycle per unit): sum(density)·df = the variance
  double df = 0.0;                // bin spacing, cycles per unit
  int segments = 0;               // segments averaged
};

/// Welch's estimate (Welch 1967, IEEE Trans. Audio Electroacoust. AU-15(2):70-73): segments
/// of `segment` samples overlapping by half, each with its mean removed and a Hann window
/// w_j = 0.5 (1 − cos(2πj/segment)) (periodic form), |FFT|² averaged and scaled by
/// 1/(fs·Σw²), doubled for 0 < f < fs/2 (one-sided). So that for white noise of variance σ²
/// the density is 2σ²/fs, and Σ density·df equals the mean-square of the (windowed,
/// mean-free) signal. `sample_rate` fs is samples per unit. Uses FFTW3; thread-safe.
/// Throws frate::Error when segment < 8, segment > x.size() or fs <= 0.
Spectrum welch_psd(std::span<const double> x, double sample_rate, std::size_t segment);

}  // namespace frate
