// A sweep that survives interruption: study.csv read back for --resume, and
// the study's outputs written whole from every result known.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/atomic_file.hpp"
#include "frate/errors.hpp"
#include "frate/pictures.hpp"
#include "frate/sweep.hpp"

namespace frate {

namespace {

// one CSV record from text[at...]: its fields, and whether a newline ended it
// (outside quotes). `at` moves past the record.
bool next_record(std::string_view text, std::size_t& at, std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  bool quoted = false;
  while (at < text.size()) {
    const char c = text[at++];
    if (quoted) {
      if (c == '"') {
        if (at < text.size() && text[at] == '"') {
          fields.back() += '"';
          ++at;
        } else {
          quoted = false;
        }
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      return true;
    } else {
      fields.back() += c;
    }
  }
  return false;  // cut short
}

std::string num_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

bool parse_double(const std::string& s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

bool parse_status(const std::string& s, CaseStatus& st) {
  for (CaseStatus c : {CaseStatus::ok, CaseStatus::input_error, CaseStatus::blow_up, CaseStatus::error,
                       CaseStatus::failed}) {
    if (s == case_status_name(c)) {
      st = c;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<CaseResult> read_study_csv_results(std::string_view text, const std::string& file_name,
                                               const Study& study, const std::vector<MetricInfo>& metrics,
                                               const CaseSource& cases) {
  auto bad = [&](int line, const std::string& problem) { return InputError({file_name, line, 0, "", ""}, problem); };
  const std::string header = study_csv_header(study, metrics);
  if (text.substr(0, header.size()) != header) {
    const std::string first(text.substr(0, std::min<std::size_t>(text.find('\n'), 40)));
    throw bad(1, fmt::format("this study.csv is not this study's (its header \"{}\" differs from \"{}\"); "
                             "remove it, or give another --out folder",
                             first, header.substr(0, std::min<std::size_t>(header.size() - 1, 40))));
  }
  // the variables, then track_seed (random track) or branch (continuation)
  const std::size_t extra = (study.random_track ? 1 : 0) + (study.design == Design::continuation ? 1 : 0);
  const std::size_t nv = study.variables.size() + extra, nm = study.metrics.size();
  std::vector<CaseResult> out;
  std::vector<bool> seen(cases.size(), false);
  std::vector<std::string> f;
  std::size_t at = header.size();
  int line = 2;
  while (at < text.size()) {
    if (!next_record(text, at, f)) break;  // the last row, cut short by the interruption
    const int this_line = line;
    for (const std::string& x : f) line += static_cast<int>(std::count(x.begin(), x.end(), '\n'));
    ++line;
    if (f.size() != nv + nm + 3) throw bad(this_line, fmt::format("expected {} fields, found {}", nv + nm + 3, f.size()));
    int id = 0;
    const auto r = std::from_chars(f[0].data(), f[0].data() + f[0].size(), id);
    if (r.ec != std::errc{} || r.ptr != f[0].data() + f[0].size() || id < 1 ||
        static_cast<std::size_t>(id) > cases.size())
      throw bad(this_line, fmt::format("\"{}\" is not a case of this study (1..{})", f[0].substr(0, 40), cases.size()));
    const Case c = cases.at(static_cast<std::size_t>(id) - 1);
    for (std::size_t j = 0; j < nv; ++j) {
      std::string name, want;
      if (j < c.values.size()) {
        name = study.variables[j].name;
        want = num_text(c.values[j]);
      } else if (study.random_track && j == c.values.size()) {
        name = "track_seed";
        want = std::to_string(c.track_seed);
      } else {
        name = "branch";
        want = c.down ? "down" : "up";
      }
      if (f[1 + j] != want)
        throw bad(this_line, fmt::format("case {} has {} = {} here but {} in this study", id, name,
                                         f[1 + j].substr(0, 40), want));
    }
    CaseResult res;
    res.id = id;
    const std::string& st = f[1 + nv + nm];
    if (st == "not_run") continue;
    if (!parse_status(st, res.status)) throw bad(this_line, fmt::format("unknown status \"{}\"", st.substr(0, 40)));
    res.message = f[2 + nv + nm];
    if (res.status == CaseStatus::ok) {
      for (std::size_t k = 0; k < nm; ++k) {
        double v = 0.0;
        if (!parse_double(f[1 + nv + k], v) || !std::isfinite(v))
          throw bad(this_line, fmt::format("case {}: metric {} \"{}\" is not a finite number", id,
                                           study.metrics[k].name(), f[1 + nv + k].substr(0, 40)));
        res.metrics.push_back(v);
      }
    }
    if (seen[static_cast<std::size_t>(id) - 1]) continue;  // the first row of a case counts
    seen[static_cast<std::size_t>(id) - 1] = true;
    out.push_back(std::move(res));
  }
  std::sort(out.begin(), out.end(), [](const CaseResult& a, const CaseResult& b) { return a.id < b.id; });
  return out;
}

StudyOutputs write_study_outputs(const Study& study, const std::string& base_deck,
                                 const std::vector<MetricInfo>& infos, const CaseSource& cases,
                                 std::vector<CaseResult> results, const std::string& dir, bool complete,
                                 bool plots) {
  namespace fs = std::filesystem;
  std::sort(results.begin(), results.end(), [](const CaseResult& a, const CaseResult& b) { return a.id < b.id; });
  StudyOutputs o;
  for (const CaseResult& r : results) o.failed += r.status != CaseStatus::ok;

  // study.csv: every case when complete, else the cases done (for --resume)
  {
    AtomicFile csv(fs::path(dir) / "study.csv");
    csv.write(study_csv_header(study, infos));
    std::size_t k = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      while (k < results.size() && results[k].id < static_cast<int>(i) + 1) ++k;
      const CaseResult* r = k < results.size() && results[k].id == static_cast<int>(i) + 1 ? &results[k] : nullptr;
      if (!r && !complete) continue;
      csv.write(study_csv_row(study, cases.at(i), r));
    }
    csv.commit();
  }

  // plots of a one-dimensional study or a two-variable grid, once it is complete; a
  // picture helper that stops leaves them out, recorded in study.json
  if (complete && plots && (is_one_dimensional(study) || (study.design == Design::grid && study.variables.size() == 2))) {
    if (!have_pictures()) {
      o.plots_missing = pictures_unavailable_reason();
    } else {
      std::vector<Case> all;
      std::vector<CaseResult> aligned(cases.size());
      for (std::size_t i = 0; i < cases.size(); ++i) all.push_back(cases.at(i));
      for (const CaseResult& r : results) aligned[static_cast<std::size_t>(r.id) - 1] = r;
      try {
        o.plots = write_metric_plots(study, infos, all, aligned, dir);
      } catch (const PicturesUnavailable& e) {
        o.plots_missing = e.what();
      }
    }
  }

  // a monte_carlo study: the failure probabilities, once complete
  if (complete && study.design == Design::monte_carlo) {
    o.exceedance = exceedance(study, infos, cases, results, cases.size());
    write_file_atomically(fs::path(dir) / "probability.csv", probability_csv(study, cases, o.exceedance));
    if (plots && have_pictures()) {
      try {
        const auto p = write_probability_plots(study, infos, cases, o.exceedance, dir);
        o.plots.insert(o.plots.end(), p.begin(), p.end());
      } catch (const PicturesUnavailable& e) {
        o.plots_missing = e.what();
      }
    }
  }

  // study.json last: its status vouches for the rest. It lists the cases that ran,
  // not every case that could have (an interrupted 10^7-case grid)
  {
    std::vector<Case> ran;
    ran.reserve(results.size());
    for (const CaseResult& r : results) ran.push_back(cases.at(static_cast<std::size_t>(r.id) - 1));
    nlohmann::json j = study_json(study, base_deck, infos, ran, results);
    j["status"] = complete ? "complete" : "interrupted";
    if (study.design == Design::monte_carlo) {
      const std::size_t g = grid_points(study);
      j["realisations"] = cases.size() / g;
      j["stopped_by_rule"] = complete && cases.size() < static_cast<std::size_t>(study.samples) * g;
      nlohmann::json ex = nlohmann::json::array();
      for (const Exceedance& e : o.exceedance) {
        nlohmann::json x = {{"metric", study.metrics[e.metric].name()},
                            {"realisations", e.realisations},
                            {"failures", e.failures},
                            {"not_ok", e.not_ok},
                            {"probability", std::isfinite(e.probability) ? nlohmann::json(e.probability) : nlohmann::json()},
                            {"interval", {e.interval.lower, e.interval.upper}}};
        const Case c = cases.at(e.point);
        for (std::size_t v = 0; v < study.variables.size(); ++v)
          if (!study.variables[v].distribution) x["at"][study.variables[v].name] = c.values[v];
        ex.push_back(x);
      }
      j["exceedance"] = ex;
    }
    j["cases_done"] = results.size();
    j["cases_total"] = cases.size();
    if (!o.plots_missing.empty()) j["plots"] = {{"missing", true}, {"why", o.plots_missing}};
    write_file_atomically(fs::path(dir) / "study.json", j.dump(2) + "\n");
  }
  return o;
}

}  // namespace frate
