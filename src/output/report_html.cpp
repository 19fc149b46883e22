// report.html: one self-contained page from an output folder's files (report.hpp).

#include "frate/report.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <nettle/sha2.h>

#include "frate/atomic_file.hpp"
#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"
#include "frate/version.hpp"
#include "input/variables.hpp"

namespace fs = std::filesystem;

namespace frate {

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  sha256_ctx ctx;
  sha256_init(&ctx);
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    const std::streamsize got = in.gcount();
    if (got > 0) sha256_update(&ctx, static_cast<std::size_t>(got), reinterpret_cast<const std::uint8_t*>(buf.data()));
  }
  if (in.bad()) throw IoError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
  sha256_digest(&ctx, digest.size(), digest.data());
  std::string hex;
  for (std::uint8_t b : digest) hex += fmt::format("{:02x}", b);
  return hex;
}

namespace {

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char s[32];
  std::strftime(s, sizeof s, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return s;
}

}  // namespace

nlohmann::json provenance_json(const Input& input) {
  using nlohmann::json;
  json j;
  j["date_utc"] = utc_now();
  j["frate_version"] = FRATE_VERSION;
  j["input_file"] = input.source;
  j["input_sha256"] = file_sha256(input.source);
  if (!input.excit.track.empty()) {
    const std::string track = resolve_track_path(input);
    j["track"] = {{"file", track}, {"sha256", file_sha256(track)}, {"speed_mph", input.excit.tspeed}};
  }
  json given = json::array(), defaulted = json::array();
  for (const detail::VariableInfo& v : detail::variable_table()) {
    if (!v.in(input.program)) continue;
    const bool assigned = std::find(input.assigned.begin(), input.assigned.end(), v.name) != input.assigned.end();
    if (!assigned && input.lines.find(std::string(v.name)) == input.lines.end()) {
      defaulted.push_back({{"name", std::string(v.name)}, {"group", std::string(v.group)},
                           {"default", detail::default_text(v, input.program)}});
      continue;
    }
    // a scalar by its name; an array by the elements the deck set
    const auto n = static_cast<std::size_t>(v.extent(input.program).size());
    for (std::size_t i = 0; i < n; ++i) {
      const std::string element = detail::element_name(v, input.program, i);
      const auto line = input.lines.find(element);
      if (v.rank > 0 && line == input.lines.end()) continue;
      given.push_back({{"name", element},
                       {"group", std::string(v.group)},
                       {"value", detail::value_text(v, input, i)},
                       {"unit", std::string(v.units)},
                       {"line", line == input.lines.end() ? 0 : line->second}});
    }
  }
  j["given"] = std::move(given);
  j["defaulted"] = std::move(defaulted);
  return j;
}

namespace {

using nlohmann::json;

std::string esc(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// a JSON value as the report prints it: numbers to 6 significant digits, null as a dash
std::string cell(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return esc(v.get<std::string>());
  return esc(v.dump());
}

std::string at(const json& j, const char* key) { return j.contains(key) ? cell(j[key]) : "-"; }

std::optional<json> read_json(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string text = read_input_file(path.string(), path.filename().string());
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError({path.string(), 0, 0, "", ""}, fmt::format("not JSON: {}", e.what()));
  }
}

std::string row(std::initializer_list<std::string> cells, const char* tag = "td") {
  std::string s = "<tr>";
  for (const std::string& c : cells) s += fmt::format("<{0}>{1}</{0}>", tag, c);
  return s + "</tr>\n";
}

// a row of a two-column table: the name (text) and its value (HTML)
std::string kv(const std::string& name, const std::string& value) {
  return "<tr><th>" + esc(name) + "</th><td>" + value + "</td></tr>\n";
}

std::string verdict_cell(const std::string& v) {
  const char* cls = v == "PASS" ? "pass" : v == "FAIL" ? "fail" : "na";
  return fmt::format("<span class=\"{}\">{}</span>", cls, esc(v));
}

// a picture's SVG for the page: the XML declaration dropped and its ids made unique, since
// cairo names the glyphs and clips of every picture alike (glyph0-1, clip1)
std::string inline_svg(const std::string& text, std::size_t n) {
  std::string s = text;
  if (s.rfind("<?xml", 0) == 0) s.erase(0, s.find("?>") == std::string::npos ? 0 : s.find("?>") + 2);
  const std::string p = fmt::format("p{}-", n);
  std::string out;
  out.reserve(s.size() + s.size() / 20);
  for (std::size_t i = 0; i < s.size();) {
    bool hit = false;
    for (std::string_view key : {std::string_view("id=\""), std::string_view("href=\"#"), std::string_view("url(#")}) {
      if (s.compare(i, key.size(), key) == 0) {
        out.append(key).append(p);
        i += key.size();
        hit = true;
        break;
      }
    }
    if (!hit) out += s[i++];
  }
  return out;
}

// the rows of a CSV file (quoted fields may hold commas)
std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::error_code ec;
  if (!fs::exists(path, ec)) return rows;
  const std::string text = read_input_file(path.string(), path.filename().string());
  std::vector<std::string> r(1);
  bool quoted = false;
  for (char c : text) {
    if (quoted) {
      if (c == '"') quoted = false;
      else r.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      r.emplace_back();
    } else if (c == '\n') {
      rows.push_back(std::move(r));
      r.assign(1, {});
    } else if (c != '\r') {
      r.back() += c;
    }
  }
  if (r.size() > 1 || !r.front().empty()) rows.push_back(std::move(r));
  return rows;
}

std::string csv_table(const std::vector<std::vector<std::string>>& rows, std::size_t max_rows) {
  if (rows.empty()) return {};
  std::string s = "<table class=\"data\">\n<tr>";
  for (const std::string& h : rows.front()) s += "<th>" + esc(h) + "</th>";
  s += "</tr>\n";
  for (std::size_t i = 1; i < rows.size() && i <= max_rows; ++i) {
    s += "<tr>";
    for (const std::string& c : rows[i])
      s += c == "PASS" || c == "FAIL" ? "<td>" + verdict_cell(c) + "</td>" : "<td>" + esc(c) + "</td>";
    s += "</tr>\n";
  }
  s += "</table>\n";
  if (rows.size() - 1 > max_rows)
    s += fmt::format("<p class=\"note\">The first {} of {} rows; the file has them all.</p>\n", max_rows, rows.size() - 1);
  return s;
}

constexpr const char* k_style = R"(
:root { --ink: #1b1b1b; --rule: #c8c8c8; --pass: #1a7f37; --fail: #b3261e; --na: #6b6b6b; }
* { box-sizing: border-box; }
body { font: 14px/1.45 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: var(--ink);
       max-width: 1100px; margin: 0 auto; padding: 24px; }
h1 { font-size: 24px; margin: 0 0 4px; } h2 { font-size: 18px; margin: 28px 0 8px; border-bottom: 2px solid var(--ink); }
h3 { font-size: 15px; margin: 18px 0 6px; }
.sub { color: var(--na); margin: 0 0 16px; }
.verdict { border: 2px solid var(--ink); padding: 10px 14px; font-size: 16px; font-weight: bold; }
.verdict.fail { border-color: var(--fail); color: var(--fail); } .verdict.pass { border-color: var(--pass); color: var(--pass); }
.verdict ul { margin: 6px 0 0; font-weight: normal; }
table { border-collapse: collapse; margin: 6px 0; }
th, td { border: 1px solid var(--rule); padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.data td { font-variant-numeric: tabular-nums; }
table.kv th { width: 13em; }
.pass { color: var(--pass); font-weight: bold; } .fail { color: var(--fail); font-weight: bold; } .na { color: var(--na); }
.hash { font-family: "DejaVu Sans Mono", monospace; font-size: 12px; word-break: break-all; }
.note { color: var(--na); font-size: 12px; }
figure { margin: 16px 0; break-inside: avoid; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { font-size: 12px; color: var(--na); }
@page { size: A4; margin: 14mm; }
@media print {
  body { max-width: none; padding: 0; font-size: 10pt; }
  h2 { break-after: avoid; page-break-after: avoid; }
  tr { break-inside: avoid; page-break-inside: avoid; }
  * { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
)";

struct Page {
  std::string title, subtitle, verdict_html, body;
  std::string appendix;  // after the pictures
};

std::string provenance_section(const json& summary) {
  std::string s = "<h2 id=\"run\">Run</h2>\n<table class=\"kv\">\n";
  const json prov = summary.value("provenance", json::object());
  s += kv("frate version", at(summary, "frate_version"));
  s += kv("run on (UTC)", at(prov, "date_utc"));
  s += kv("report written (UTC)", esc(utc_now()));
  s += kv("program", at(summary, "program"));
  s += kv("fidelity", at(summary, "fidelity") +
                     (summary.value("fidelity", "") == "1981" ? " (reproduces the 1981 printout, quirks included)"
                                                              : " (the documented model)"));
  s += kv("status", at(summary, "status"));
  s += kv("deck", at(summary, "deck"));
  if (prov.contains("input_sha256")) {
    std::string h = "<span class=\"hash\">" + at(prov, "input_sha256") + "</span>";
    // the deck as it is now, against the one that ran
    const std::string deck = summary.value("deck", "");
    std::error_code ec;
    if (!deck.empty() && fs::exists(deck, ec)) {
      try {
        if (file_sha256(deck) != prov["input_sha256"].get<std::string>())
          h += " <span class=\"fail\">the file has changed since the run</span>";
      } catch (const IoError&) {
      }
    }
    s += kv("deck SHA-256", h);
  }
  if (prov.contains("track")) {
    const json& t = prov["track"];
    s += kv("track file", at(t, "file"));
    s += kv("track SHA-256", "<span class=\"hash\">" + at(t, "sha256") + "</span>");
    s += kv("speed on the track, mph", at(t, "speed_mph"));
  }
  if (summary.contains("run")) {
    const json& r = summary["run"];
    s += kv("time, s", fmt::format("{} to {} (stored from STARTM), DELTAT {}", at(r, "startm_s"), at(r, "stoptm_s"),
                              at(r, "deltat_s")));
    s += kv("steps / stored frames", fmt::format("{} / {}", at(r, "steps"), at(r, "stored_frames")));
  }
  if (summary.contains("excitation")) {
    const json& e = summary["excitation"];
    std::string kinds;
    for (const char* k : {"sinein", "recsin", "pulse", "hunt"})
      if (e.value(k, false)) kinds += std::string(kinds.empty() ? "" : ", ") + k;
    s += kv("excitation", fmt::format("{}; FQ {} Hz, DIN {} in", kinds.empty() ? std::string("none") : esc(kinds), at(e, "fq_hz"),
                                 at(e, "din_in")));
  }
  if (summary.contains("failure") && !summary["failure"].is_null())
    s += kv("numerical failure", at(summary["failure"], "message"));
  s += "</table>\n";
  return s;
}

std::string inputs_section(const json& prov) {
  if (!prov.contains("given")) return {};
  std::string s = "<h2 id=\"inputs\">Input: given and defaulted</h2>\n";
  s += fmt::format("<p>{} values given (deck line; 0 = the command line), {} variables left at the manual's "
                   "defaults.</p>\n",
                   prov["given"].size(), prov.value("defaulted", json::array()).size());
  s += "<table class=\"data\">\n" + row({"variable", "group", "value", "unit", "line"}, "th");
  for (const json& g : prov["given"])
    s += row({at(g, "name"), at(g, "group"), at(g, "value"), at(g, "unit"), at(g, "line")});
  s += "</table>\n<h3>Defaulted</h3>\n<p class=\"defaulted\">";
  bool first = true;
  for (const json& d : prov.value("defaulted", json::array())) {
    s += fmt::format("{}{} = {}", first ? "" : "; ", at(d, "name"), at(d, "default"));
    first = false;
  }
  return s + "</p>\n";
}

// criteria.json: the verdict box and the table
void criteria_part(const json& c, Page& page) {
  const json list = c.value("criteria", json::array());
  std::vector<std::string> failing;
  std::size_t judged = 0;
  for (const json& e : list) {
    if (!e.value("evaluated", true)) continue;
    ++judged;
    if (e.value("verdict", "") == "FAIL") failing.push_back(e.value("id", "?"));
  }
  const json set = c.value("set", json::object());
  if (failing.empty()) {
    page.verdict_html = fmt::format("<div class=\"verdict pass\">All {} of {} criteria PASS ({})</div>\n", judged, list.size(),
                                    at(set, "name"));
  } else {
    page.verdict_html = fmt::format("<div class=\"verdict fail\">{} of {} criteria FAIL ({}):<ul>", failing.size(),
                                    list.size(), at(set, "name"));
    for (const json& e : list)
      if (e.value("verdict", "") == "FAIL")
        page.verdict_html += fmt::format("<li>{}: {} {} {} {}, worst {} at t = {} s (margin {})</li>", at(e, "id"),
                                         at(e, "stat"), at(e, "pass_if"), at(e, "limit"), at(e, "unit"), at(e, "worst"),
                                         at(e, "time_s"), at(e, "margin"));
    page.verdict_html += "</ul></div>\n";
  }
  if (c.value("interrupted", false))
    page.verdict_html += "<p class=\"fail\">The run stopped early: the verdicts cover the steps taken.</p>\n";

  std::string& s = page.body;
  s += "<h2 id=\"criteria\">Criteria</h2>\n";
  s += fmt::format("<p>Set <b>{}</b>: {}. Source: {}.<br>Judged on every integration step ({} steps of {} s) from "
                   "t = {} s (STARTM){}.</p>\n",
                   at(set, "name"), at(set, "title"), at(set, "source"), at(c, "samples"), at(c, "step_s"),
                   at(c, "judged_from_s"),
                   c.contains("speed_ft_per_s") && !c["speed_ft_per_s"].is_null()
                       ? fmt::format(", speed {} ft/s ({:.4g} mph)", at(c, "speed_ft_per_s"),
                                     c["speed_ft_per_s"].get<double>() * 15.0 / 22.0)
                       : std::string());
  s += "<table class=\"data\">\n" + row({"criterion", "source", "statistic", "limit", "limit confirmed", "worst", "where",
                                         "time, s", "margin", "margin %", "verdict"},
                                        "th");
  for (const json& e : list) {
    const std::string limit = fmt::format("{} {} {}", at(e, "pass_if"), at(e, "limit"), e.value("evaluated", true) ? at(e, "unit") : "");
    const std::string confirmed = e.value("limit_confirmed", true) ? "yes" : "<span class=\"fail\">to be confirmed</span>";
    const std::string id = fmt::format("{}<br><span class=\"note\">{}</span>", at(e, "id"), at(e, "title"));
    const std::string stat = fmt::format("{} of {}, {} window, {}", at(e, "stat"), at(e, "quantity"), at(e, "window"),
                                         at(e, "filter"));
    if (!e.value("evaluated", true)) {
      s += row({id, at(e, "source"), stat, limit, confirmed, "-", "not evaluated: " + at(e, "why_not"), "-", "-", "-",
                verdict_cell("NOT EVALUATED")});
      continue;
    }
    const std::string pct = e.contains("margin_fraction") && e["margin_fraction"].is_number()
                                ? fmt::format("{:.1f}", 100.0 * e["margin_fraction"].get<double>())
                                : std::string("-");
    s += row({id, at(e, "source"), stat, limit, confirmed, at(e, "worst"), at(e, "worst_instance"), at(e, "time_s"),
              at(e, "margin"), pct, verdict_cell(e.value("verdict", "-"))});
  }
  s += "</table>\n<p class=\"note\">Margin is worst − limit for a lower limit and limit − worst for an upper one; "
       "below 0 fails. A limit \"to be confirmed\" is one the criteria file marks as not checked against its "
       "source.</p>\n";
}

std::string channels_section(const json& summary) {
  if (!summary.contains("channels")) return {};
  std::string s = "<h2 id=\"channels\">Channel summary</h2>\n<table class=\"data\">\n";
  s += row({"channel", "title", "unit", "min", "max", "RMS", "time of peak, s"}, "th");
  for (const json& c : summary["channels"])
    s += row({at(c, "key"), at(c, "title"), at(c, "unit"), at(c, "min"), at(c, "max"), at(c, "rms"), at(c, "t_peak_s")});
  return s + "</table>\n";
}

void run_page(const fs::path& dir, const json& summary, Page& page) {
  page.title = fmt::format("frate run: {}", summary.value("deck", "?"));
  page.subtitle = fmt::format("{}, {} mode", summary.value("program", "?"), summary.value("fidelity", "?"));
  page.body += provenance_section(summary);
  if (const auto c = read_json(dir / "criteria.json")) criteria_part(*c, page);
  else page.verdict_html = "<div class=\"verdict\">No criteria judged (the run had no --criteria)</div>\n";
  if (summary.value("status", "complete") != "complete")
    page.verdict_html += fmt::format("<p class=\"fail\">The run is {}: its outputs hold it up to then.</p>\n",
                                     esc(summary.value("status", "?")));
  page.body += channels_section(summary);
  page.appendix += inputs_section(summary.value("provenance", json::object()));
}

void sweep_page(const fs::path& dir, const json& study, Page& page) {
  page.title = fmt::format("frate sweep: {}", study.value("title", study.value("study", "?")));
  page.subtitle = fmt::format("base deck {}, {} design, {} mode", study.value("base_deck", "?"), study.value("design", "?"),
                              study.value("compat", "?"));
  const json count = study.value("status_count", json::object());
  const int ok = count.value("ok", 0);
  const std::size_t n = study.value("cases", json::array()).size();
  page.verdict_html = fmt::format("<div class=\"verdict {}\">{} of {} cases ran ({} failed)</div>\n",
                                  ok == static_cast<int>(n) ? "pass" : "fail", ok, n, n - static_cast<std::size_t>(ok));
  std::string& s = page.body;
  s += "<h2 id=\"run\">Study</h2>\n<table class=\"kv\">\n";
  s += kv("frate version", esc(FRATE_VERSION) + " (this report)");
  s += kv("report written (UTC)", esc(utc_now()));
  for (const char* k : {"study", "base_deck"}) {
    const std::string file = study.value(k, "");
    std::string h;
    try {
      h = file.empty() ? "-" : "<span class=\"hash\">" + file_sha256(file) + "</span> (hashed when the report was written)";
    } catch (const IoError&) {
      h = "<span class=\"na\">the file cannot be read now</span>";
    }
    s += kv(k, at(study, k));
    s += kv(std::string(k) + " SHA-256", h);
  }
  s += kv("fidelity", at(study, "compat"));
  s += kv("design", at(study, "design"));
  std::string vars;
  for (const json& v : study.value("variables", json::array())) vars += esc(v.value("name", "?")) + ": " + cell(v.value("values", json::array())) + "<br>";
  s += kv("variables", vars);
  s += kv("set", cell(study.value("set", json::object())));
  if (study.contains("track")) s += kv("track", cell(study["track"]));
  s += "</table>\n<h2 id=\"cases\">Cases</h2>\n";
  s += csv_table(read_csv(dir / "study.csv"), 500);
  for (const json& f : study.value("failed", json::array()))
    s += fmt::format("<p class=\"fail\">case {}: {}: {}</p>\n", at(f, "id"), at(f, "status"), at(f, "message"));
}

void regime_page(const fs::path& dir, const json& r, Page& page) {
  page.title = fmt::format("frate regime {}: {}", r.value("regime", "?"), r.value("deck", "?"));
  const json set = r.value("set", json::object());
  page.subtitle = fmt::format("criteria {}, {} mode", set.value("name", "?"), r.value("fidelity", "?"));
  const json vc = r.value("critical_speed_mph", json());
  std::vector<std::string> failing;
  for (const json& c : r.value("criteria", json::array()))
    if (c.value("verdict", "") == "FAIL") failing.push_back(c.value("id", "?"));
  page.verdict_html =
      vc.is_null()
          ? fmt::format("<div class=\"verdict pass\">Critical speed: none. All {} criteria PASS at every speed run</div>\n",
                        r.value("criteria", json::array()).size())
          : fmt::format("<div class=\"verdict fail\">Critical speed: {} mph. {} of {} criteria FAIL at some speed</div>\n",
                        cell(vc), failing.size(), r.value("criteria", json::array()).size());
  std::string& s = page.body;
  s += "<h2 id=\"run\">Regime</h2>\n<table class=\"kv\">\n";
  s += kv("frate version", esc(FRATE_VERSION));
  s += kv("report written (UTC)", esc(utc_now()));
  s += kv("deck", at(r, "deck"));
  s += kv("deck SHA-256", "<span class=\"hash\">" + at(r, "deck_sha256") + "</span>");
  s += kv("fidelity", at(r, "fidelity"));
  const json speeds = r.value("speeds_mph", json::array());
  s += kv("speeds, mph", speeds.empty() ? "-" : fmt::format("{} to {} ({} runs)", cell(speeds.front()), cell(speeds.back()), speeds.size()));
  s += kv("depth DIN, in", at(r, "depth_in"));
  s += kv("rail length, ft", at(r, "rail_length_ft"));
  s += kv("criteria set", fmt::format("{}: {}. Source: {}", at(set, "name"), at(set, "title"), at(set, "source")));
  s += "</table>\n<h2 id=\"criteria\">Criteria</h2>\n<table class=\"data\">\n";
  s += row({"criterion", "source", "limit", "limit confirmed", "worst margin %", "at mph", "failing speeds", "verdict"}, "th");
  for (const json& c : r.value("criteria", json::array())) {
    const json w = c.value("worst_margin_fraction", json());
    s += row({fmt::format("{}<br><span class=\"note\">{}</span>", at(c, "id"), at(c, "title")), at(c, "source"),
              fmt::format("{} {} {}", at(c, "pass_if"), at(c, "limit"), at(c, "unit")),
              c.value("limit_confirmed", true) ? "yes" : "<span class=\"fail\">to be confirmed</span>",
              w.is_number() ? fmt::format("{:.1f}", 100.0 * w.get<double>()) : "-", at(c, "at_mph"),
              c.value("failing_speeds", "").empty() ? "none" : at(c, "failing_speeds"), verdict_cell(c.value("verdict", "-"))});
  }
  s += "</table>\n<h2 id=\"speeds\">Every speed</h2>\n";
  s += csv_table(read_csv(dir / "regime.csv"), 1000);
}

std::string pictures_section(const fs::path& dir) {
  std::vector<fs::path> svgs;
  std::error_code ec;
  for (const fs::path& d : {dir, dir / "plots", dir / "modes"}) {
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.is_regular_file(ec) && e.path().extension() == ".svg") svgs.push_back(e.path());
  }
  std::sort(svgs.begin(), svgs.end());
  if (svgs.empty()) return "<h2 id=\"pictures\">Pictures</h2>\n<p class=\"na\">No pictures in the folder.</p>\n";
  std::string s = "<h2 id=\"pictures\">Pictures</h2>\n";
  for (std::size_t i = 0; i < svgs.size(); ++i)
    s += fmt::format("<figure>{}<figcaption>{}</figcaption></figure>\n",
                     inline_svg(read_input_file(svgs[i].string(), "picture"), i),
                     esc(fs::relative(svgs[i], dir, ec).string()));
  return s;
}

}  // namespace

std::string write_html_report(const std::string& dir_name) {
  const fs::path dir(dir_name);
  Page page;
  if (const auto summary = read_json(dir / "summary.json")) run_page(dir, *summary, page);
  else if (const auto study = read_json(dir / "study.json")) sweep_page(dir, *study, page);
  else if (const auto regime = read_json(dir / "regime.json")) regime_page(dir, *regime, page);
  else
    throw InputError({dir_name, 0, 0, "", ""},
                     "no summary.json (frate run --out), study.json (frate sweep) or regime.json (frate regime) in "
                     "the folder: nothing to report");
  page.body += pictures_section(dir) + page.appendix;
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"generator\" content=\"frate " FRATE_VERSION "\">\n";
  html += "<title>" + esc(page.title) + "</title>\n<style>" + k_style + "</style>\n</head>\n<body>\n";
  html += "<header><h1>" + esc(page.title) + "</h1>\n<p class=\"sub\">" + esc(page.subtitle) + "</p></header>\n";
  html += "<section id=\"verdicts\">\n" + page.verdict_html + "</section>\n<main>\n" + page.body;
  html += "</main>\n<footer><p class=\"note\">Written by frate " FRATE_VERSION " from the files in this folder. "
          "Every number is as frate wrote it there; the criteria's sources and limits are those of the criteria "
          "file named above (docs/criteria.md).</p></footer>\n</body>\n</html>\n";
  const std::string path = (dir / "report.html").string();
  write_file_atomically(path, html);
  return path;
}

}  // namespace frate
