#pragma once
// Output at a chosen sample rate and the power spectral density of run channels
// (frate run --sample-hz F, --psd CHANNEL[,CHANNEL]; docs/outputs.md, docs/track.md §4).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "frate/channels.hpp"
#include "frate/input.hpp"
#include "frate/results.hpp"

namespace frate {

struct Model;

/// The steps between stored frames that give `sample_hz` samples per second at the deck's
/// DELTAT: N = 1/(F·DELTAT), which must be a whole number ≥ 1 (to 1e-6 relative): the CSV
/// holds integration steps, never interpolated values. Throws InputError (the deck, CONTRL,
/// DELTAT) naming the nearest rates otherwise.
long sample_every_steps(const Input& in, double sample_hz);

/// The channels of a comma-separated list of keys or "G.C" (group.curve). Throws InputError
/// (variable --psd) for an empty list or an unknown channel.
std::vector<const Channel*> psd_channels(const Input& input, std::string_view list);
std::vector<const Channel*> psd_channels(Program program, std::string_view list);

/// The Welch segment for n samples: the largest power of two ≤ n/4 (so at least 7 half-
/// overlapped segments are averaged), 16 to 65,536. Throws InputError (variable --psd) when
/// n < 64.
std::size_t psd_segment(std::size_t n);

/// Welch's one-sided PSD of x sampled at `sample_hz` (welch_psd, dsp.hpp), as JSON:
/// sample_hz, segment, segments, df_hz, variance (of x, mean removed), integral (Σ density·df),
/// frequency_hz [...], density [...] in x²/Hz.
nlohmann::json psd_json(std::span<const double> x, double sample_hz);

/// psd_json of each channel over the stored history (STARTM..STOPTM, every `every_steps`
/// steps), with "channel" (key), "title" and "unit" (x²/Hz), in order. Throws InputError as
/// psd_segment().
nlohmann::json run_psd_json(const Model& model, const Results& results, long every_steps,
                            const std::vector<const Channel*>& channels);

/// One picture per entry of run_psd_json()'s array, `dir`/psd_<channel>.png and .svg: the
/// density against frequency on decades (the zero-frequency bin left out). Returns the
/// pictures' paths without extension; none when there are no pictures (have_pictures()).
std::vector<std::string> write_psd_pictures(const nlohmann::json& psd, const std::string& dir);

}  // namespace frate
