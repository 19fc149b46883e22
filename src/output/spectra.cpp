// --sample-hz and --psd (frate/spectra.hpp).

#include "frate/spectra.hpp"

#include <cmath>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/dsp.hpp"
#include "frate/errors.hpp"
#include "frate/model.hpp"
#include "frate/pictures.hpp"

namespace frate {

namespace {

SourceLocation option_at(std::string_view option) { return SourceLocation{"command line", 0, 0, "", std::string(option)}; }

SourceLocation deltat_at(const Input& in) {
  int line = 0;
  if (auto it = in.lines.find("DELTAT"); it != in.lines.end()) line = it->second;
  return SourceLocation{in.source, line, 0, "CONTRL", "DELTAT"};
}

}  // namespace

long sample_every_steps(const Input& in, double sample_hz) {
  const double dt = in.contrl.deltat;
  const double top = 1.0 / dt;
  if (!(sample_hz > 0.0) || !std::isfinite(sample_hz))
    throw InputError(option_at("--sample-hz"), fmt::format("the rate must be > 0 Hz, not {:g}", sample_hz));
  // the run stores a frame every N steps from STARTM: at least one must fall before STOPTM
  // (this also keeps N far from overflowing a long)
  const double span = in.contrl.stoptm - in.contrl.startm;
  if (!(sample_hz * span >= 1.0 - 1e-9))
    throw InputError(option_at("--sample-hz"),
                     fmt::format("{:g} Hz stores no frame between STARTM and STOPTM ({:g} s): the lowest rate is "
                                 "1/(STOPTM - STARTM) = {:g} Hz",
                                 sample_hz, span, 1.0 / span));
  const double n = top / sample_hz;
  const double whole = std::round(n);
  if (whole >= 1.0 && std::fabs(n - whole) <= 1e-6 * n) return static_cast<long>(whole);
  const double lo = std::max(1.0, std::floor(n)), hi = std::max(1.0, std::ceil(n));
  throw InputError(deltat_at(in),
                   fmt::format("--sample-hz {:g}: the CSV holds whole integration steps of DELTAT = {:g} s, so "
                               "the rates are {:g}/N Hz; the nearest are {:g} and {:g} Hz",
                               sample_hz, dt, top, top / hi, top / lo));
}

namespace {

std::vector<const Channel*> psd_channels(std::span<const Channel> channels, Program program, std::string_view list) {
  std::vector<const Channel*> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = list.find(',', pos);
    std::string_view name = list.substr(pos, comma == std::string_view::npos ? list.size() - pos : comma - pos);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    if (name.empty()) throw InputError(option_at("--psd"), "an empty channel name: give keys or G.C, comma separated");
    const Channel* ch = find_channel(channels, name);
    if (!ch)
      throw InputError(option_at("--psd"), fmt::format("no such {} channel '{}' (give \"G.C\", IPLOT group.curve, or "
                                                       "a key, docs/outputs.md)",
                                                       program_name(program), name));
    out.push_back(ch);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

}  // namespace

std::vector<const Channel*> psd_channels(const Input& input, std::string_view list) {
  return psd_channels(all_channels(input), input.program, list);
}

std::vector<const Channel*> psd_channels(Program program, std::string_view list) {
  return psd_channels(all_channels(program), program, list);
}

std::size_t psd_segment(std::size_t n) {
  if (n < 64)
    throw InputError(option_at("--psd"),
                     fmt::format("{} stored frames: a spectrum needs at least 64 (lengthen STOPTM - STARTM or raise "
                                 "--sample-hz)",
                                 n));
  std::size_t s = 16;
  while (s * 2 <= n / 4 && s < 65536) s *= 2;
  return s;
}

nlohmann::json psd_json(std::span<const double> x, double sample_hz) {
  const std::size_t seg = psd_segment(x.size());
  const Spectrum sp = welch_psd(x, sample_hz, seg);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= static_cast<double>(x.size());
  double integral = 0.0;
  for (double d : sp.density) integral += d * sp.df;
  return nlohmann::json{{"sample_hz", sample_hz},     {"segment", seg},         {"segments", sp.segments},
                        {"df_hz", sp.df},             {"variance", var},        {"integral", integral},
                        {"frequency_hz", sp.frequency}, {"density", sp.density}};
}

nlohmann::json run_psd_json(const Model& model, const Results& results, long every_steps,
                            const std::vector<const Channel*>& channels) {
  const double fs = 1.0 / (static_cast<double>(every_steps) * model.deltat);
  nlohmann::json out = nlohmann::json::array();
  std::vector<double> x;
  x.reserve(results.history.size());
  for (const Channel* ch : channels) {
    x.clear();
    for (const FrameView f : results.history) x.push_back(ch->value(model, f));
    nlohmann::json j = psd_json(x, fs);
    j["channel"] = std::string(ch->key);
    j["title"] = std::string(ch->title);
    j["unit"] = fmt::format("{}^2/Hz", ch->unit);
    out.push_back(std::move(j));
  }
  return out;
}

std::vector<std::string> write_psd_pictures(const nlohmann::json& psd, const std::string& dir) {
  std::vector<std::string> out;
  if (!have_pictures()) return out;
  for (const nlohmann::json& j : psd) {
    const std::string key = j.at("channel").get<std::string>();
    PlotSpec spec;
    spec.title = fmt::format("power spectral density: {} (Welch, {} segments of {})", j.at("title").get<std::string>(),
                             j.at("segments").get<long>(), j.at("segment").get<long>());
    spec.x_label = "frequency, Hz";
    spec.y_label = fmt::format("{}, {}", key, j.at("unit").get<std::string>());
    spec.log_x = spec.log_y = true;
    spec.curves.push_back({key, j.at("frequency_hz").get<std::vector<double>>(), j.at("density").get<std::vector<double>>()});
    const std::string base = fmt::format("{}/psd_{}", dir, key);
    write_plot(spec, base);
    out.push_back(base);
  }
  return out;
}

}  // namespace frate
