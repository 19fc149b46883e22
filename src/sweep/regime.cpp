// The standard regimes: a perturbation per speed, the criteria per run, the report.

#include "frate/atomic_file.hpp"
#include "frate/regime.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/model.hpp"
#include "frate/numbers.hpp"
#include "frate/pictures.hpp"
#include "frate/report.hpp"
#include "frate/run_criteria.hpp"
#include "frate/sweep.hpp"
#include "frate/track.hpp"
#include "frate/track_curves.hpp"
#include "frate/variables.hpp"

namespace fs = std::filesystem;

namespace frate {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

double wrap_deg(double a) {
  double r = std::fmod(a, 360.0);
  if (r < 0.0) r += 360.0;
  return r >= 360.0 ? r - 360.0 : r;
}

std::string cell(double v) { return std::isnan(v) ? "" : shortest(v); }

}  // namespace

std::string_view regime_name(Regime r) {
  switch (r) {
    case Regime::twist_roll: return "twist-roll";
    case Regime::pitch_bounce: return "pitch-bounce";
    case Regime::yaw_sway: return "yaw-sway";
    case Regime::spiral: return "spiral";
    case Regime::curving: return "curving";
  }
  return "twist-roll";
}

Regime parse_regime(std::string_view name) {
  std::string s(name);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "twist-roll" || s == "twist_roll") return Regime::twist_roll;
  if (s == "pitch-bounce" || s == "pitch_bounce") return Regime::pitch_bounce;
  if (s == "yaw-sway" || s == "yaw_sway") return Regime::yaw_sway;
  if (s == "spiral") return Regime::spiral;
  if (s == "curving") return Regime::curving;
  throw InputError({"", 0, 0, "", "regime"},
                   fmt::format("unknown regime \"{}\" (twist-roll, pitch-bounce, yaw-sway, spiral, curving)", name));
}

namespace {

bool on_curves(Regime r) { return r == Regime::spiral || r == Regime::curving; }
constexpr double k_rear_start_ft = 10.0;  // the rear truck into the first tangent at t = 0

double route_ft(const RegimeSpec& spec) { return 2.0 * spec.tangent_ft + 2.0 * spec.spiral_ft + spec.curve_ft; }

}  // namespace

Alignment regime_alignment(const RegimeSpec& spec) {
  using K = AlignmentElement::Kind;
  const auto hand = spec.hand >= 0 ? AlignmentElement::Hand::right : AlignmentElement::Hand::left;
  std::vector<AlignmentElement> e = {{K::tangent, spec.tangent_ft}, {K::spiral, spec.spiral_ft},
                                     {K::curve, spec.curve_ft, spec.radius_ft, hand, spec.cant_in},
                                     {K::spiral, spec.spiral_ft}, {K::tangent, spec.tangent_ft}};
  return Alignment(std::move(e), fmt::format("the {} regime's route", regime_name(spec.regime)));
}

std::vector<double> curving_regime_speeds(const RegimeSpec& spec) {
  std::vector<double> v;
  for (double eu : spec.deficiencies_in) {
    const double ft_s = curving::curve_speed_ft_per_s(spec.radius_ft, spec.cant_in, eu);
    if (!(ft_s > 0.0))
      throw InputError({"", 0, 0, "", "--deficiencies"},
                       fmt::format("a cant deficiency of {:g} in on a {:g} in cant gives no speed (E + E_u <= 0)", eu,
                                   spec.cant_in));
    v.push_back(ft_s / curving::ft_per_s_per_mph);
  }
  return v;
}

Input regime_input(const Input& base, const RegimeSpec& spec, double speed_mph) {
  if (on_curves(spec.regime)) {
    Input in = base;
    Excit& e = in.excit;
    e.sinein = e.recsin = e.pulse = e.hunt = false;
    e.track.clear();
    e.tspeed = speed_mph;
    e.taccel = 0.0;
    // from the rear truck 10 ft into the first tangent to the same 10 ft into the last one
    const double run_ft = route_ft(spec) - spec.tangent_ft;
    in.contrl.stoptm = run_ft / (speed_mph * curving::ft_per_s_per_mph);
    validate(in);
    return in;
  }
  Input in = base;
  JointedTrack track;
  track.speed_mph = speed_mph;
  track.rail_length_ft = spec.rail_length_ft;
  track.joints = spec.regime == Regime::pitch_bounce ? Joints::square : Joints::staggered;
  apply_jointed_track(in, track);
  Excit& e = in.excit;
  e.din = spec.depth_in;
  e.vin = 0.0;
  e.gin = 0.0;
  e.pulse = false;
  e.hunt = false;
  e.track.clear();  // RECSIN, not a geometry file
  if (spec.regime == Regime::yaw_sway) {
    // a lateral cusp at each joint of one rail line; the A truck meets it L later
    e.amp = {0.0, 1.0, 0.0, 0.0, 1.0, 0.0};
    e.phas[1] = 0.0;
    e.phas[4] = wrap_deg(180.0 * (in.vehic.l / 12.0) / spec.rail_length_ft);
  } else {
    e.amp = {1.0, 0.0, 1.0, 1.0, 0.0, 1.0};
  }
  validate(in);
  const double nyquist = 0.5 / in.contrl.deltat;
  if (!(e.fq < nyquist)) {
    int line = 0;
    if (auto it = in.lines.find("DELTAT"); it != in.lines.end()) line = it->second;
    throw InputError({in.source, line, 0, "CONTRL", "DELTAT"},
                     fmt::format("at {:g} mph the joints come at FQ = {:g} Hz, not below the Nyquist frequency "
                                 "1/(2 DELTAT) = {:g} Hz of DELTAT = {:g} s: lower the speeds or DELTAT",
                                 speed_mph, e.fq, nyquist, in.contrl.deltat));
  }
  return in;
}

double RegimeResult::critical_speed_mph() const {
  for (const RegimeCase& c : cases) {
    if (!c.ok) continue;
    for (char p : c.pass)
      if (!p) return c.speed_mph;
  }
  return k_nan;
}

RegimeVerdict RegimeResult::verdict(std::size_t k) const {
  RegimeVerdict v;
  double run_from = k_nan, run_to = k_nan;
  auto flush = [&] {
    if (std::isnan(run_from)) return;
    v.failing += fmt::format("{}{}", v.failing.empty() ? "" : ", ",
                             run_from == run_to ? fmt::format("{:g}", run_from) : fmt::format("{:g}-{:g}", run_from, run_to));
    run_from = run_to = k_nan;
  };
  for (const RegimeCase& rc : cases) {
    if (!rc.ok || k >= rc.margin_fraction.size() || std::isnan(rc.margin_fraction[k])) continue;
    ++v.evaluated;
    if (std::isnan(v.worst_margin) || rc.margin_fraction[k] < v.worst_margin)
      v.worst_margin = rc.margin_fraction[k], v.at_mph = rc.speed_mph;
    if (!rc.pass[k]) {
      ++v.failing_speeds;
      if (std::isnan(run_from)) run_from = rc.speed_mph;
      run_to = rc.speed_mph;
    } else {
      flush();
    }
  }
  flush();
  return v;
}

std::string regime_verdict_lines(const RegimeResult& r, const std::string& where) {
  int evaluated = 0, n_failing = 0;
  std::string failing, lines;
  for (std::size_t k = 0; k < r.set.criteria.size(); ++k) {
    const RegimeVerdict v = r.verdict(k);
    if (v.evaluated == 0) continue;
    ++evaluated;
    if (v.failing_speeds == 0) continue;
    ++n_failing;
    const std::string& id = r.set.criteria[k].id;
    failing += (failing.empty() ? "" : ", ") + id;
    lines += fmt::format("  FAIL {}: at {} of {} speeds ({} mph); worst margin {:.1f} % at {:g} mph\n", id,
                         v.failing_speeds, v.evaluated, v.failing, 100.0 * v.worst_margin, v.at_mph);
  }
  const std::size_t missing = r.set.criteria.size() - static_cast<std::size_t>(evaluated);
  const std::string tail = fmt::format("set {}{}; verdicts in {}", r.set.name,
                                       missing ? fmt::format(", {} not evaluated", missing) : "", where);
  if (failing.empty()) return fmt::format("{0} of {0} criteria PASS at every speed ({1})\n", evaluated, tail);
  return fmt::format("{} of {} criteria FAIL: {} ({})\n", n_failing, evaluated, failing, tail) + lines;
}

RegimeResult run_regime(const Input& base, const std::string& deck_name, const RegimeSpec& spec,
                        const criteria::CriteriaSet& set, int jobs, const std::atomic<bool>* cancel) {
  RegimeResult out;
  out.spec = spec;
  out.deck = deck_name;
  out.set = set;
  const std::size_t nc = set.criteria.size();
  const CompatProfile profile = compat_profile(spec.fidelity, base.program);

  // each speed is a case of the sweep pool: margins, then worst values, then pass flags
  std::vector<Case> cases;
  for (std::size_t i = 0; i < spec.speeds_mph.size(); ++i) cases.push_back({static_cast<int>(i) + 1, {spec.speeds_mph[i]}});
  std::vector<std::string> units(nc);
  std::mutex units_mutex;
  const CaseRunner runner = [&](const Case& c) -> std::vector<double> {
    if (cancel && cancel->load()) throw Error("not run: the command was interrupted");
    const Input in = regime_input(base, spec, c.values[0]);
    Model model = build_model(in, profile);
    if (on_curves(spec.regime))
      put_on_curves(model, std::make_shared<AlignmentPath>(regime_alignment(spec)),
                    k_rear_start_ft + 0.5 * in.vehic.l / 12.0, true);
    const criteria::CriteriaReport rep = criteria::evaluate_run(set, model, mph_to_ft_per_s(c.values[0]));
    std::vector<double> v(3 * nc, k_nan);
    for (std::size_t k = 0; k < nc && k < rep.results.size(); ++k) {
      const criteria::CriterionResult& r = rep.results[k];
      if (!r.available) continue;
      v[k] = r.margin_fraction;
      v[nc + k] = r.worst;
      v[2 * nc + k] = r.pass ? 1.0 : 0.0;
      std::lock_guard<std::mutex> lock(units_mutex);
      if (units[k].empty()) units[k] = r.unit;
    }
    if (rep.interrupted) throw NumericalError(rep.t.empty() ? 0.0 : rep.t.back(), "-", "the run stopped early");
    return v;
  };
  const std::vector<CaseResult> results = run_cases(cases, runner, jobs);
  out.units = units;
  out.interrupted = cancel && cancel->load();
  for (std::size_t i = 0; i < results.size(); ++i) {
    RegimeCase rc;
    rc.speed_mph = spec.speeds_mph[i];
    rc.ok = results[i].status == CaseStatus::ok;
    rc.message = results[i].message;
    if (rc.ok) {
      const std::vector<double>& v = results[i].metrics;
      rc.margin_fraction.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(nc));
      rc.worst.assign(v.begin() + static_cast<std::ptrdiff_t>(nc), v.begin() + static_cast<std::ptrdiff_t>(2 * nc));
      for (std::size_t k = 0; k < nc; ++k) rc.pass.push_back(!(v[2 * nc + k] == 0.0));
    }
    out.cases.push_back(std::move(rc));
  }
  return out;
}

std::string write_regime_report(const RegimeResult& r, const std::string& dir, bool plots) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", dir, ec.message()));
  const std::size_t nc = r.set.criteria.size();

  // regime.csv: one row per speed
  std::string csv = with_unit("speed_mph", "mph");
  for (std::size_t k = 0; k < nc; ++k) {
    const std::string& id = r.set.criteria[k].id;
    csv += fmt::format(",{},{},verdict({})", with_unit(fmt::format("margin_fraction({})", id), "-"),
                       with_unit(fmt::format("worst({})", id), k < r.units.size() ? r.units[k] : ""), id);
  }
  csv += ",status,message\n";
  for (const RegimeCase& c : r.cases) {
    csv += fmt::format("{}", c.speed_mph);
    for (std::size_t k = 0; k < nc; ++k) {
      if (c.ok) csv += fmt::format(",{},{},{}", cell(c.margin_fraction[k]), cell(c.worst[k]),
                                   std::isnan(c.margin_fraction[k]) && std::isnan(c.worst[k]) ? "" : c.pass[k] ? "PASS" : "FAIL");
      else csv += ",,,";
    }
    std::string msg = c.message;
    for (char& ch : msg)
      if (ch == '"' || ch == '\n') ch = '\'';
    csv += fmt::format(",{},\"{}\"\n", c.ok ? "ok" : "failed", msg);
  }
  write_file_atomically((fs::path(dir) / "regime.csv").string(), csv);

  // one picture per criterion: margin fraction against speed, the limit at 0
  std::vector<std::string> pics(nc);
  std::string pictures_missing = !plots || have_pictures() ? std::string() : pictures_unavailable_reason();
  if (plots && pictures_missing.empty()) {
    try {
    for (std::size_t k = 0; k < nc; ++k) {
      Curve m{"margin / |limit|", {}, {}};
      for (const RegimeCase& c : r.cases)
        if (c.ok && !std::isnan(c.margin_fraction[k])) m.x.push_back(c.speed_mph), m.y.push_back(c.margin_fraction[k]);
      if (m.x.empty()) continue;
      PlotSpec p;
      p.title = fmt::format("{} {}: {} ({})", regime_name(r.spec.regime), r.set.name, r.set.criteria[k].id,
                            r.set.criteria[k].title);
      p.x_label = "speed, mph";
      p.y_label = "margin, fraction of the limit (below 0 fails)";
      Curve lim{"limit (margin 0)", {m.x.front(), m.x.back()}, {0.0, 0.0}};
      p.curves.push_back(std::move(m));
      p.curves.push_back(std::move(lim));
      const std::string base = (fs::path(dir) / ("margin_" + r.set.criteria[k].id)).string();
      write_plot(p, base);
      pics[k] = "margin_" + r.set.criteria[k].id + ".svg";
    }
    } catch (const PicturesUnavailable& e) {  // a helper that hung: the report goes on without them
      pictures_missing = e.what();
      pics.assign(nc, std::string());
    }
  }

  // report.md
  std::string md;
  md += fmt::format("# {} regime: {}\n\n", regime_name(r.spec.regime), r.deck);
  if (r.interrupted)
    md += "**Interrupted:** the speeds not run are listed as failed below; the rest are whole.\n\n";
  if (!pictures_missing.empty()) md += fmt::format("**Pictures left out:** {}\n\n", pictures_missing);
  md += fmt::format("Criteria set **{}**: {}  \nSource: {}\n\n", r.set.name, r.set.title, r.set.source);
  if (on_curves(r.spec.regime))
    md += fmt::format("Route: {:g} ft tangent, {:g} ft spiral, a {}-hand curve of R = {:g} ft ({:.3f} deg) with {:g} in "
                      "of cant for {:g} ft, {:g} ft spiral, {:g} ft tangent (a designed alignment, docs/curving.md; "
                      "no irregularities); the car from its rear truck {:g} ft into the first tangent to as far into "
                      "the last, at constant speed; speeds {:g} to {:g} mph ({} runs){}. The route's defaults are "
                      "frate's, not taken from a standard.\n\n",
                      r.spec.tangent_ft, r.spec.spiral_ft, r.spec.hand >= 0 ? "right" : "left", r.spec.radius_ft,
                      curving::degree_from_radius(r.spec.radius_ft), r.spec.cant_in, r.spec.curve_ft, r.spec.spiral_ft,
                      r.spec.tangent_ft, k_rear_start_ft, r.spec.speeds_mph.empty() ? 0.0 : r.spec.speeds_mph.front(),
                      r.spec.speeds_mph.empty() ? 0.0 : r.spec.speeds_mph.back(), r.cases.size(),
                      r.spec.deficiencies_in.empty()
                          ? std::string()
                          : fmt::format(", the curve's speeds at cant deficiencies {:g} to {:g} in",
                                        r.spec.deficiencies_in.front(), r.spec.deficiencies_in.back()));
  else
  md += fmt::format("Perturbation: {} on {:g}-ft rail, RECSIN inputs (Section 6.3: the joint shape in closed form, not a sampled track file, see "
                    "docs/criteria.md, Regimes), depth DIN = {:g} in "
                    "peak-to-peak; speeds {:g} to {:g} mph ({} runs). The depth and the speed range are frate's "
                    "defaults, not taken from a standard (docs/criteria.md).\n\n",
                    r.spec.regime == Regime::twist_roll     ? "staggered joints, vertical"
                    : r.spec.regime == Regime::pitch_bounce ? "square joints, vertical"
                                                            : "a lateral cusp at each joint",
                    r.spec.rail_length_ft, r.spec.depth_in, r.spec.speeds_mph.empty() ? 0.0 : r.spec.speeds_mph.front(),
                    r.spec.speeds_mph.empty() ? 0.0 : r.spec.speeds_mph.back(), r.cases.size());
  const double vc = r.critical_speed_mph();
  md += std::isnan(vc) ? "**Critical speed: none** - every criterion passes at every speed run.\n\n"
                       : fmt::format("**Critical speed: {:g} mph** - the lowest speed at which a criterion fails.\n\n", vc);
  md += "| criterion | limit | worst margin | at mph | failing speeds |\n|---|---|---|---|---|\n";
  // regime.json: what report.md says, for `frate report` (report.hpp)
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json js;
  js["regime"] = std::string(regime_name(r.spec.regime));
  js["deck"] = r.deck;
  js["deck_sha256"] = file_sha256(r.deck);
  js["fidelity"] = std::string(fidelity_name(r.spec.fidelity));
  js["depth_in"] = r.spec.depth_in;
  js["rail_length_ft"] = r.spec.rail_length_ft;
  js["speeds_mph"] = r.spec.speeds_mph;
  js["critical_speed_mph"] = number(vc);
  js["set"] = {{"name", r.set.name}, {"title", r.set.title}, {"source", r.set.source}, {"file", r.set.file}};
  nlohmann::json jcrit = nlohmann::json::array();
  for (std::size_t k = 0; k < nc; ++k) {
    const auto& c = r.set.criteria[k];
    const RegimeVerdict v = r.verdict(k);
    md += fmt::format("| {} ({}){} | {} {:g} {} | {} | {} | {} |\n", c.id, c.title, c.confirmed ? "" : " *to be confirmed*",
                      criteria::compare_name(c.compare), c.limit, k < r.units.size() ? r.units[k] : "",
                      std::isnan(v.worst_margin) ? "not evaluated" : fmt::format("{:.1f} %", 100.0 * v.worst_margin),
                      std::isnan(v.at_mph) ? "" : fmt::format("{:g}", v.at_mph), v.failing.empty() ? "none" : v.failing);
    jcrit.push_back({{"id", c.id}, {"title", c.title}, {"source", c.source},
                     {"pass_if", std::string(criteria::compare_name(c.compare))}, {"limit", c.limit},
                     {"unit", k < r.units.size() ? r.units[k] : ""}, {"limit_confirmed", c.confirmed},
                     {"worst_margin_fraction", number(v.worst_margin)}, {"at_mph", number(v.at_mph)},
                     {"failing_speeds", v.failing},
                     {"verdict", std::isnan(v.worst_margin) ? "NOT EVALUATED" : v.failing.empty() ? "PASS" : "FAIL"}});
  }
  js["criteria"] = std::move(jcrit);
  nlohmann::json jcases = nlohmann::json::array();
  for (const RegimeCase& c : r.cases) {
    nlohmann::json e{{"speed_mph", c.speed_mph}, {"ok", c.ok}};
    if (!c.ok) e["message"] = c.message;
    jcases.push_back(std::move(e));
  }
  js["cases"] = std::move(jcases);
  write_file_atomically((fs::path(dir) / "regime.json").string(), js.dump(2) + "\n");
  md += "\nMargin is (worst - limit) for a lower limit and (limit - worst) for an upper one, as a fraction of "
        "|limit|; below 0 fails. regime.csv has every speed.\n\n";
  int failed = 0;
  for (const RegimeCase& c : r.cases)
    if (!c.ok) ++failed;
  if (failed) {
    md += fmt::format("{} run{} failed and are left out:\n\n", failed, failed == 1 ? "" : "s");
    for (const RegimeCase& c : r.cases)
      if (!c.ok) md += fmt::format("- {:g} mph: {}\n", c.speed_mph, c.message);
    md += "\n";
  }
  for (std::size_t k = 0; k < nc; ++k)
    if (!pics[k].empty()) md += fmt::format("![{}]({})\n\n", r.set.criteria[k].id, pics[k]);
  const std::string path = (fs::path(dir) / "report.md").string();
  write_file_atomically(path, md);
  return path;
}

}  // namespace frate
