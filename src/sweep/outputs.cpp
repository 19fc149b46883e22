// What a sweep leaves in its folder: study.csv, study.json, the metric plots.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <ostream>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/pictures.hpp"
#include "frate/numbers.hpp"
#include "frate/sweep.hpp"
#include "frate/variables.hpp"

namespace frate {

namespace {

std::string num(double v) { return shortest(v); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) {
    if (c == '"') r += '"';
    r += c;
  }
  return r + '"';
}

nlohmann::json json_num(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

std::string file_stem(const std::string& metric) {
  std::string s;
  for (char c : metric) {
    if (std::isalnum(static_cast<unsigned char>(c))) s += c;
    else if (c == '.') s += '_';
    else if (!s.empty() && s.back() != '_') s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

}  // namespace

std::string with_unit(const std::string& name, std::string unit) {
  // a vector of mixed units ("lb/in, in.lb/rad") reads as alternatives
  for (std::size_t at = unit.find(", "); at != std::string::npos; at = unit.find(", ", at)) unit.replace(at, 2, " or ");
  return fmt::format("{} [{}]", name, unit.empty() ? "-" : unit);
}

namespace {

std::string variable_label(const std::string& name) {
  if (name == k_track_speed) return "speed, mph";
  if (name == k_track_rail_length) return "rail length, ft";
  return name;
}

}  // namespace

std::string study_csv_header(const Study& study, const std::vector<MetricInfo>& metrics) {
  std::string h = "case";
  for (const auto& v : study.variables) {
    const std::string unit = v.name == k_track_speed         ? "mph"
                             : v.name == k_track_rail_length ? "ft"
                                                             : variable_unit(v.name);
    h += ',' + csv_field(with_unit(v.name, unit));
  }
  if (study.random_track) h += ",track_seed";
  if (study.design == Design::continuation) h += ",branch";
  for (std::size_t k = 0; k < study.metrics.size(); ++k)
    h += ',' + csv_field(with_unit(study.metrics[k].name(), k < metrics.size() ? metrics[k].unit : ""));
  return h + ",status,message\n";
}

std::string study_csv_row(const Study& study, const Case& c, const CaseResult* r) {
  std::string row = std::to_string(c.id);
  for (double v : c.values) row += ',' + num(v);
  if (study.random_track) row += ',' + std::to_string(c.track_seed);
  if (study.design == Design::continuation) row += c.down ? ",down" : ",up";
  for (std::size_t k = 0; k < study.metrics.size(); ++k) {
    row += ',';
    if (r && r->status == CaseStatus::ok && k < r->metrics.size()) row += num(r->metrics[k]);
  }
  row += ',';
  row += r ? std::string(case_status_name(r->status)) : std::string("not_run");
  row += ',';
  if (r) row += csv_field(r->message);
  return row + '\n';
}

void write_study_csv(const Study& study, const std::vector<MetricInfo>& metrics, const std::vector<Case>& cases,
                     const std::vector<CaseResult>& results, std::ostream& out) {
  out << study_csv_header(study, metrics);
  for (std::size_t i = 0; i < cases.size(); ++i)
    out << study_csv_row(study, cases[i], i < results.size() ? &results[i] : nullptr);
}

// a variable's values are listed in study.json up to this many
constexpr std::size_t k_listed_values = 10000;

nlohmann::json study_json(const Study& study, const std::string& base_deck,
                          const std::vector<MetricInfo>& metrics, const std::vector<Case>& cases,
                          const std::vector<CaseResult>& results) {
  using nlohmann::json;
  json j;
  j["study"] = study.source;
  if (!study.title.empty()) j["title"] = study.title;
  j["base_deck"] = base_deck;
  j["compat"] = std::string(fidelity_name(study.fidelity));
  j["design"] = std::string(design_name(study.design));
  if (study.design == Design::random || study.design == Design::monte_carlo) {
    j["samples"] = study.samples;
    j["seed"] = study.seed;
  }
  if (study.design == Design::monte_carlo) {
    j["sampling"] = study.latin_hypercube ? "latin_hypercube" : "random";
    if (study.until)
      j["until"] = {{"half_width", study.until->half_width}, {"batch", study.until->batch},
                    {"interval", "Clopper-Pearson 95 %"}};
  }
  json vars = json::array();
  for (const auto& v : study.variables) {
    json x;
    x["name"] = v.name;
    if (const auto& d = v.distribution) {
      using K = Distribution::Kind;
      const bool u = d->kind == K::uniform;
      switch (d->kind) {
        case K::uniform: x["distribution"] = "uniform"; break;
        case K::normal: x["distribution"] = "normal"; break;
        case K::lognormal: x["distribution"] = "lognormal"; break;
        case K::triangular: x["distribution"] = "triangular"; break;
      }
      if (d->kind == K::triangular) {
        x["low"] = d->a;
        x["mode"] = d->b;
        x["high"] = d->c;
      } else {
        x[u ? "low" : "mean"] = d->a;
        x[u ? "high" : "sd"] = d->b;
      }
      if (d->truncated) x["truncate"] = {d->lo, d->hi};
    } else if (v.values.size() > k_listed_values) {
      // a 10^7-value range: its extent, not every value (the cases that ran list theirs)
      x["count"] = v.values.size();
      x["first"] = json_num(v.values.front());
      x["last"] = json_num(v.values.back());
    } else {
      json vals = json::array();
      for (double d : v.values) vals.push_back(json_num(d));
      x["values"] = vals;
    }
    vars.push_back(x);
  }
  j["variables"] = vars;
  json set = json::object();
  for (const auto& s : study.settings) set[s.name] = s.value;
  j["set"] = set;
  if (study.track && study.random_track) {
    const StudyRandomTrack& r = *study.random_track;
    j["track"] = {{"speed_mph", study.track->speed_mph},
                  {"random", {{"class", r.track_class}, {"length_ft", r.length_ft}, {"spacing_ft", r.spacing_ft},
                              {"band_ft", {r.min_wavelength_ft, r.max_wavelength_ft}}}}};
  } else if (study.track) {
    j["track"] = {{"speed_mph", study.track->speed_mph},
                  {"rail_length_ft", study.track->rail_length_ft},
                  {"joints", std::string(joints_name(study.track->joints))}};
  }
  json ms = json::array();
  for (std::size_t k = 0; k < study.metrics.size(); ++k) {
    const MetricSpec& m = study.metrics[k];
    json x;
    x["name"] = m.name();
    if (m.kind == MetricSpec::Kind::channel) {
      x["kind"] = "channel";
      x["channel"] = m.channel;
      x["stat"] = std::string(statistic_name(m.stat));
    } else if (m.kind == MetricSpec::Kind::criterion) {
      x["kind"] = "criteria";
      x["set"] = m.criteria_set;
      x["criterion"] = m.criterion;
    } else {
      x["kind"] = m.kind == MetricSpec::Kind::separations ? "separations" : "min_wheel_load";
    }
    if (m.fail_below) x["fail_below"] = *m.fail_below;
    if (m.fail_above) x["fail_above"] = *m.fail_above;
    if (k < metrics.size()) {
      if (!metrics[k].channel_key.empty()) x["channel_key"] = metrics[k].channel_key;
      x["title"] = metrics[k].title;
      x["unit"] = metrics[k].unit;
    }
    ms.push_back(x);
  }
  j["metrics"] = ms;
  json cs = json::array();
  for (const Case& c : cases) {
    json vals = json::array();
    for (double d : c.values) vals.push_back(json_num(d));
    json one = {{"id", c.id}, {"values", vals}};
    if (study.random_track) one["track_seed"] = c.track_seed;
    if (study.design == Design::continuation) one["branch"] = c.down ? "down" : "up";
    cs.push_back(one);
  }
  j["cases"] = cs;
  json count = {{"ok", 0}, {"input_error", 0}, {"blow_up", 0}, {"error", 0}, {"failed", 0}};
  json failed = json::array();
  for (const CaseResult& r : results) {
    count[std::string(case_status_name(r.status))] = count[std::string(case_status_name(r.status))].get<int>() + 1;
    if (r.status != CaseStatus::ok)
      failed.push_back({{"id", r.id}, {"status", std::string(case_status_name(r.status))}, {"message", r.message}});
  }
  j["status_count"] = count;
  j["failed"] = failed;
  return j;
}

bool is_one_dimensional(const Study& study) {
  if (study.variables.empty()) return false;
  if (study.design == Design::grid) return study.variables.size() == 1;
  return study.design == Design::zip || study.design == Design::continuation;
}

std::vector<std::string> write_metric_plots(const Study& study, const std::vector<MetricInfo>& metrics,
                                            const std::vector<Case>& cases,
                                            const std::vector<CaseResult>& results,
                                            const std::string& dir) {
  std::vector<std::string> written;
  // a grid of two variables: the metric against the first, one curve per value of the second
  const bool two = study.design == Design::grid && study.variables.size() == 2;
  if (!is_one_dimensional(study) && !two) return written;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", dir, ec.message()));
  const std::string& xname = study.variables.front().name;
  for (std::size_t k = 0; k < study.metrics.size(); ++k) {
    const std::string name = study.metrics[k].name();
    const MetricInfo* info = k < metrics.size() ? &metrics[k] : nullptr;
    const bool branches = study.design == Design::continuation;
    std::vector<Curve> curves;
    std::vector<double> second;  // the second variable's values, in order of first appearance
    for (std::size_t i = 0; i < cases.size() && i < results.size(); ++i) {
      const CaseResult& r = results[i];
      if (r.status != CaseStatus::ok || k >= r.metrics.size() || !std::isfinite(r.metrics[k])) continue;
      std::size_t at = 0;
      if (two) {
        const double v = cases[i].values[1];
        at = static_cast<std::size_t>(std::find(second.begin(), second.end(), v) - second.begin());
        if (at == second.size()) {
          second.push_back(v);
          curves.push_back({fmt::format("{} = {:g}", study.variables[1].name, v), {}, {}});
        }
      } else if (branches) {  // a continuation: the way up and the way down
        if (curves.empty()) {
          curves.push_back({name + ", speed rising", {}, {}});
          curves.push_back({name + ", speed falling", {}, {}});
        }
        at = cases[i].down ? 1 : 0;
      } else if (curves.empty()) {
        curves.push_back({name, {}, {}});
      }
      curves[at].x.push_back(cases[i].values.front());
      curves[at].y.push_back(r.metrics[k]);
    }
    // each curve in the order of its x (a grid's first variable may vary fastest or slowest)
    for (Curve& c : curves) {
      std::vector<std::size_t> order(c.x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.x[a] < c.x[b]; });
      Curve sorted{c.label, {}, {}};
      for (std::size_t i : order) sorted.x.push_back(c.x[i]), sorted.y.push_back(c.y[i]);
      c = std::move(sorted);
    }
    Curve curve{name, {}, {}};
    if (!two && !branches && !curves.empty()) curve = std::move(curves.front());
    PlotSpec spec;
    spec.title = fmt::format("{} vs {}", info ? info->title : name, xname == k_track_speed ? std::string("speed") : xname);
    if (two) spec.title += fmt::format(", one curve per {}", study.variables[1].name);
    spec.x_label = variable_label(xname);
    spec.y_label = info && info->unit != "-" && !info->unit.empty() ? fmt::format("{}, {}", name, info->unit) : name;
    // a criterion's margin: its limit is 0
    if (two || branches) {
      spec.curves = std::move(curves);
      if (spec.curves.empty()) continue;
    } else {
      spec.curves.push_back(std::move(curve));
    }
    if (study.metrics[k].kind == MetricSpec::Kind::criterion) {
      double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
      for (const Curve& c : spec.curves)
        if (!c.x.empty()) x0 = std::min(x0, c.x.front()), x1 = std::max(x1, c.x.back());
      if (x0 <= x1) spec.curves.push_back({"limit (margin 0; below fails)", {x0, x1}, {0.0, 0.0}});
    }
    const std::string base = (std::filesystem::path(dir) / ("metric_" + file_stem(name))).string();
    write_plot(spec, base);
    written.push_back(base);
  }
  return written;
}

std::string probability_csv(const Study& study, const CaseSource& cases, const std::vector<Exceedance>& e) {
  std::string s;
  for (const StudyVariable& v : study.variables)
    if (!v.distribution) s += v.name + ',';
  s += "metric,realisations,failures,not_ok,probability,lower95,upper95,half_width";
  for (double q : k_exceedance_quantiles) s += fmt::format(",q{:02.0f}", 100.0 * q);
  s += '\n';
  for (const Exceedance& x : e) {
    const Case c = cases.at(x.point);  // realisation 0 of the grid point
    for (std::size_t j = 0; j < study.variables.size(); ++j)
      if (!study.variables[j].distribution) s += num(c.values[j]) + ',';
    s += fmt::format("{},{},{},{},{},{},{},{}", study.metrics[x.metric].name(), x.realisations, x.failures, x.not_ok,
                     num(x.probability), num(x.interval.lower), num(x.interval.upper), num(x.interval.half_width()));
    for (double q : x.quantiles) s += ',' + num(q);
    s += '\n';
  }
  return s;
}

std::vector<std::string> write_probability_plots(const Study& study, const std::vector<MetricInfo>&,
                                                 const CaseSource& cases, const std::vector<Exceedance>& e,
                                                 const std::string& dir) {
  std::vector<std::string> written;
  // against the one listed variable (a grid of speeds)
  std::size_t x_var = study.variables.size(), listed = 0;
  for (std::size_t j = 0; j < study.variables.size(); ++j)
    if (!study.variables[j].distribution) {
      x_var = j;
      ++listed;
    }
  if (listed != 1) return written;
  const std::string& xname = study.variables[x_var].name;
  for (std::size_t m = 0; m < study.metrics.size(); ++m) {
    if (!study.metrics[m].judged()) continue;
    Curve p{"failure probability", {}, {}}, lo{"95 % interval, lower (Clopper-Pearson)", {}, {}},
        hi{"95 % interval, upper", {}, {}};
    for (const Exceedance& x : e) {
      if (x.metric != m || x.realisations == 0) continue;
      const double v = cases.at(x.point).values[x_var];
      p.x.push_back(v);
      p.y.push_back(x.probability);
      lo.x.push_back(v);
      lo.y.push_back(x.interval.lower);
      hi.x.push_back(v);
      hi.y.push_back(x.interval.upper);
    }
    if (p.x.empty()) continue;
    const std::string name = study.metrics[m].name();
    PlotSpec spec;
    const MetricSpec& ms = study.metrics[m];
    spec.title = fmt::format("probability that {} fails vs {}",
                             ms.kind == MetricSpec::Kind::criterion ? ms.criterion + " (" + ms.criteria_set + ")" : name,
                             xname == k_track_speed ? std::string("speed") : xname);
    spec.x_label = variable_label(xname);
    spec.y_label = "failure probability";
    spec.curves = {std::move(p), std::move(lo), std::move(hi)};
    const std::string base = (std::filesystem::path(dir) / ("probability_" + file_stem(name))).string();
    write_plot(spec, base);
    written.push_back(base);
  }
  return written;
}

// ---------------------------------------------------------------------------
// results as bytes: per result id, status, message length and bytes, metric
// count and raw doubles; little-endian machines of one kind assumed

namespace {

template <typename T>
void put(std::string& s, const T& v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

template <typename T>
T get(std::string_view s, std::size_t& at) {
  if (at + sizeof(T) > s.size()) throw Error("truncated sweep results");
  T v;
  std::memcpy(&v, s.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

}  // namespace

std::string serialize_results(const std::vector<CaseResult>& results) {
  std::string s;
  put<std::uint64_t>(s, results.size());
  for (const CaseResult& r : results) {
    put<std::int32_t>(s, r.id);
    put<std::int32_t>(s, static_cast<std::int32_t>(r.status));
    put<std::uint64_t>(s, r.message.size());
    s += r.message;
    put<std::uint64_t>(s, r.metrics.size());
    for (double m : r.metrics) put<double>(s, m);
  }
  return s;
}

std::vector<CaseResult> deserialize_results(std::string_view bytes) {
  std::size_t at = 0;
  const auto n = get<std::uint64_t>(bytes, at);
  std::vector<CaseResult> out;
  out.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, bytes.size())));
  for (std::uint64_t i = 0; i < n; ++i) {
    CaseResult r;
    r.id = get<std::int32_t>(bytes, at);
    const auto st = get<std::int32_t>(bytes, at);
    if (st < 0 || st > static_cast<std::int32_t>(CaseStatus::failed)) throw Error("corrupt sweep results");
    r.status = static_cast<CaseStatus>(st);
    const auto len = get<std::uint64_t>(bytes, at);
    if (at + len > bytes.size()) throw Error("truncated sweep results");
    r.message.assign(bytes.data() + at, static_cast<std::size_t>(len));
    at += static_cast<std::size_t>(len);
    const auto nm = get<std::uint64_t>(bytes, at);
    if (nm > bytes.size()) throw Error("corrupt sweep results");
    for (std::uint64_t k = 0; k < nm; ++k) r.metrics.push_back(get<double>(bytes, at));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace frate
