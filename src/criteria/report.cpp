// The verdicts: the SAFETY CRITERIA table of the listing, criteria.json, the pictures
// of failing criteria, and whole-or-absent files.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/criteria.hpp"
#include "frate/numbers.hpp"
#include "frate/pictures.hpp"

namespace fs = std::filesystem;

namespace frate::criteria {

namespace {

std::string num(double v) {
  if (std::isnan(v)) return "-";
  return fmt::format("{:.4g}", v);
}

// " deg" after a value; nothing for a ratio ("-")
std::string unit_suffix(const std::string& unit) { return unit == "-" || unit.empty() ? "" : " " + unit; }

nlohmann::json json_num(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

}  // namespace

std::string criteria_table(const CriteriaReport& r) {
  std::string s;
  s += "\n\n                                        SAFETY CRITERIA\n\n";
  s += fmt::format(" SET: {}{}\n", r.set_name, r.set_title.empty() ? "" : " - " + r.set_title);
  if (!r.set_source.empty()) s += fmt::format(" SOURCE: {}\n", r.set_source);
  s += fmt::format(" EVALUATED ON EVERY INTEGRATION STEP: {} STEPS OF {:g} S", r.samples, r.dt_s);
  if (r.speed_ft_per_s > 0.0) s += fmt::format(", SPEED {:.4g} FT/S ({:.4g} MPH)", r.speed_ft_per_s, r.speed_ft_per_s * 15.0 / 22.0);
  if (r.speed_ft_per_s > 0.0 && r.accel_ft_per_s2 != 0.0)
    s += fmt::format(" AT T = 0, {:+.4g} FT/S2 ({:+.4g} MPH/S): DISTANCE WINDOWS AT EACH MOMENT'S SPEED", r.accel_ft_per_s2,
                     r.accel_ft_per_s2 * 15.0 / 22.0);
  s += "\n";
  s += fmt::format(" JUDGED FROM T = {:g} S (STARTM); FILTERED FROM THE FIRST STEP\n", r.judged_from_s);
  if (r.interrupted) s += " THE RUN STOPPED EARLY: THE VERDICTS COVER THE STEPS TAKEN\n";
  s += "\n";
  s += fmt::format(" {:<28} {:>4} {:>9} {:>10}  {:<28} {:>9} {:>9} {:>10} {:>8}  {}\n", "CRITERION", "STAT", "LIMIT",
                   "WORST", "WHERE", "TIME S", "DIST FT", "MARGIN", "MARGIN%", "VERDICT");
  for (const CriterionResult& c : r.results) {
    const std::string limit = fmt::format("{}{}", compare_name(c.compare), num(c.limit));
    if (!c.available) {
      s += fmt::format(" {:<28} {:>4} {:>9} {:>10}  {}\n", c.id, stat_name(c.stat), limit, "-",
                       "NOT EVALUATED: " + c.why);
      continue;
    }
    const std::string where = c.instance.substr(c.instance.find('.') == std::string::npos ? 0 : c.instance.find('.') + 1);
    s += fmt::format(" {:<28} {:>4} {:>9} {:>10}  {:<28} {:>9.4f} {:>9} {:>10} {:>8}  {}{}\n", c.id, stat_name(c.stat),
                     limit, num(c.worst), where, c.t_s, r.speed_ft_per_s > 0.0 ? fmt::format("{:.1f}", c.distance_ft) : "-",
                     num(c.margin), std::isnan(c.margin_fraction) ? "-" : fmt::format("{:.1f}", 100.0 * c.margin_fraction),
                     c.pass ? "PASS" : "FAIL", c.confirmed ? "" : " (LIMIT TO BE CONFIRMED)");
  }
  s += fmt::format("\n {} OF {} CRITERIA FAIL. FILTERS ARE ZERO-PHASE (GAIN |H|^2); WINDOWS AS IN docs/criteria.md.\n",
                   r.failures(), r.results.size());
  return s;
}

std::string verdict_lines(const CriteriaReport& r, const std::string& where) {
  int evaluated = 0;
  std::string failing;
  for (const CriterionResult& c : r.results) {
    evaluated += c.available;
    if (c.available && !c.pass) failing += (failing.empty() ? "" : ", ") + c.id;
  }
  const int missing = static_cast<int>(r.results.size()) - evaluated;
  const std::string tail = fmt::format("set {}{}{}; verdicts in {}", r.set_name,
                                       missing ? fmt::format(", {} not evaluated", missing) : "",
                                       r.interrupted ? ", the run stopped early: over the steps taken" : "", where);
  if (failing.empty()) return fmt::format("{0} of {0} criteria PASS ({1})\n", evaluated, tail);
  std::string s = fmt::format("{} of {} criteria FAIL: {} ({})\n", r.failures(), evaluated, failing, tail);
  for (const CriterionResult& c : r.results) {
    if (!c.available || c.pass) continue;
    s += fmt::format("  FAIL {}: {} {}{} ({}, window from t = {:.4f} s), limit {} {}{}; margin {}{}\n", c.id,
                     stat_name(c.stat), num(c.worst), unit_suffix(c.unit), c.instance, c.t_s, compare_name(c.compare), num(c.limit),
                     c.confirmed ? "" : " (to be confirmed)", num(c.margin),
                     std::isnan(c.margin_fraction) ? "" : fmt::format(" ({:.1f} %)", 100.0 * c.margin_fraction));
  }
  return s;
}

nlohmann::json criteria_json(const CriteriaReport& r) {
  nlohmann::json j;
  j["set"] = {{"name", r.set_name}, {"title", r.set_title}, {"source", r.set_source}, {"file", r.set_file}};
  j["step_s"] = r.dt_s;
  j["samples"] = r.samples;
  j["judged_from_s"] = r.judged_from_s;
  j["speed_ft_per_s"] = r.speed_ft_per_s > 0.0 ? nlohmann::json(r.speed_ft_per_s) : nlohmann::json(nullptr);
  j["accel_ft_per_s2"] = r.accel_ft_per_s2;
  j["interrupted"] = r.interrupted;
  j["failures"] = r.failures();
  j["all_pass"] = r.all_pass();
  nlohmann::json list = nlohmann::json::array();
  for (const CriterionResult& c : r.results) {
    nlohmann::json e;
    e["id"] = c.id;
    e["title"] = c.title;
    e["source"] = c.source;
    e["quantity"] = c.quantity;
    e["filter"] = c.filter;
    e["window"] = c.window;
    e["stat"] = std::string(stat_name(c.stat));
    e["pass_if"] = std::string(compare_name(c.compare));
    e["limit"] = c.limit;
    e["limit_confirmed"] = c.confirmed;
    e["evaluated"] = c.available;
    if (!c.available) {
      e["why_not"] = c.why;
    } else {
      e["unit"] = c.unit;
      e["worst_instance"] = c.instance;
      e["worst"] = json_num(c.worst);
      e["time_s"] = step_time(c.t_s);
      e["distance_ft"] = r.speed_ft_per_s > 0.0 ? nlohmann::json(c.distance_ft) : nlohmann::json(nullptr);
      e["margin"] = json_num(c.margin);
      e["margin_fraction"] = json_num(c.margin_fraction);
      e["verdict"] = c.pass ? "PASS" : "FAIL";
    }
    list.push_back(std::move(e));
  }
  j["criteria"] = std::move(list);
  return j;
}


std::vector<std::string> write_criteria_pictures(const CriteriaReport& r, const std::string& dir) {
  std::vector<std::string> out;
  if (!have_pictures()) return out;
  for (const CriterionResult& c : r.results) {
    if (!c.available || c.pass || c.statistic.empty() || c.judged_from >= r.t.size()) continue;
    // the judged statistic by window start, from STARTM: what the verdict compares with the limit
    const std::size_t n = std::min(c.statistic.size(), r.t.size() - c.judged_from);
    const auto t0 = r.t.begin() + static_cast<std::ptrdiff_t>(c.judged_from);
    PlotSpec p;
    p.title = fmt::format("{}: {} over {} windows from STARTM = {:g} s; worst {} at {:.3f} s, limit {} {}", c.id,
                          stat_name(c.stat), c.window, r.judged_from_s, num(c.worst), c.t_s, compare_name(c.compare),
                          num(c.limit));
    p.x_label = "start of the window, s";
    p.y_label = fmt::format("{} of {}{}", stat_name(c.stat), c.instance, c.unit == "-" ? "" : ", " + c.unit);
    p.curves.push_back({fmt::format("{} of each {} window ({}, {})", stat_name(c.stat), c.window, c.instance, c.filter),
                        {t0, t0 + static_cast<std::ptrdiff_t>(n)},
                        {c.statistic.begin(), c.statistic.begin() + static_cast<std::ptrdiff_t>(n)}});
    const double t_end = *(t0 + static_cast<std::ptrdiff_t>(n - 1));
    p.curves.push_back({fmt::format("limit {} {}{}", compare_name(c.compare), num(c.limit),
                                    c.confirmed ? "" : " (to be confirmed)"),
                        {*t0, t_end},
                        {c.limit, c.limit}});
    // the worst window: its span, from the limit to the worst value and back
    const std::size_t last = std::min(r.t.size() - 1, c.window_start + std::max<std::size_t>(1, c.window_samples) - 1);
    const double w0 = c.t_s, w1 = r.t[last];
    p.curves.push_back({fmt::format("worst window, {:.3f} to {:.3f} s: {}{}", w0, w1, num(c.worst), unit_suffix(c.unit)),
                        {w0, w0, w1, w1},
                        {c.limit, c.worst, c.worst, c.limit}});
    const std::string base = (fs::path(dir) / ("criterion_" + c.id)).string();
    write_plot(p, base);
    out.push_back(base);
  }
  return out;
}

}  // namespace frate::criteria
