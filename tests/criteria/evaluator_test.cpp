// The evaluator on real runs: the rock-and-roll resonance of the FRATX1 example car
// (docs/sweep.md: 18.5 mph on 39-ft staggered rail) and a wheel lift.

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "frate/compat.hpp"
#include "frate/criteria.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run_criteria.hpp"
#include "frate/simulator.hpp"
#include "frate/track.hpp"

using namespace frate;
using namespace frate::criteria;

namespace {

Input jointed(double speed_mph, double din_in) {
  Input in = read_input(std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml");
  apply_jointed_track(in, {speed_mph, 39.0, Joints::staggered});
  in.excit.din = din_in;
  in.contrl.debug = false;
  return in;
}

const char* k_set =
    "name = \"test\"\n"
    "[[criterion]]\n"
    "id = \"wheel\"\n"
    "quantity = \"wheel_load_ratio\"\n"
    "filter = { type = \"lowpass\", cutoff_Hz = 25 }\n"
    "window = { distance_ft = 5 }\n"
    "stat = \"min\"\n"
    "pass_if = \">\"\n"
    "limit = 0.1\n"
    "[[criterion]]\n"
    "id = \"roll\"\n"
    "quantity = \"carbody_roll\"\n"
    "window = { time_s = 100 }\n"
    "stat = \"p2p\"\n"
    "pass_if = \"<=\"\n"
    "limit = 6\n"
    "[[criterion]]\n"
    "id = \"lift\"\n"
    "quantity = \"wheel_load_ratio\"\n"
    "stat = \"min\"\n"
    "pass_if = \">\"\n"
    "limit = 0\n";

class Feed final : public StepObserver {
 public:
  explicit Feed(CriteriaEvaluator& e) : e_(e) {}
  void on_frame(long, const FrameView& f) override { e_.push(f); }
  CriteriaEvaluator& e_;
};

}  // namespace

TEST(CriteriaEvaluator, RockAndRollMarginsAreSmallestAtResonance) {
  const CriteriaSet set = parse_criteria(k_set, "test.toml");
  const std::vector<double> speeds{8.0, 12.0, 16.0, 18.5, 21.0, 25.0, 30.0};
  std::vector<double> wheel, roll;
  for (double v : speeds) {
    const Input in = jointed(v, 0.5);
    const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
    const CriteriaReport r = evaluate_run(set, m, mph_to_ft_per_s(v));
    ASSERT_EQ(r.results.size(), 3u);
    ASSERT_TRUE(r.results[0].available);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.samples, static_cast<std::size_t>(m.n_steps) + 1);  // every step, the initial frame too
    wheel.push_back(r.results[0].margin_fraction);
    roll.push_back(r.results[1].margin_fraction);
  }
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (speeds[i] == 18.5) continue;
    EXPECT_LT(wheel[3], wheel[i]) << speeds[i] << " mph";
    EXPECT_LT(roll[3], roll[i]) << speeds[i] << " mph";
  }
}

TEST(CriteriaEvaluator, WheelLiftFailsAtTheSeparationTime) {
  // 0.9 in at 20 mph lifts B right first at 6.85 s. RECSIN starts at |sin 0| - 0.5, a
  // DIN/2 step of the rail at t = 0 that unloads a wheel in the initial frame: judge from 1 s
  const double v = 20.0;
  const Input in = jointed(v, 0.9);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  const CriteriaSet set = parse_criteria(k_set, "test.toml");
  CriteriaEvaluator ev(set, m, m.deltat, mph_to_ft_per_s(v));
  ev.judge_from(1.0);
  Simulator sim(m);
  Feed feed(ev);
  feed.on_frame(0, sim.frame());
  ASSERT_TRUE(sim.advance_to(m.n_steps, feed));
  const CriteriaReport r = ev.finish();

  // the first wheel-rail spring (1, 3, 7, 9) to separate
  double t_lift = -1.0;
  int spring = 0;
  for (const Separation& s : sim.separations())
    if (s.t > 1.0 && (s.spring == 1 || s.spring == 3 || s.spring == 7 || s.spring == 9)) {
      t_lift = s.t, spring = s.spring;
      break;
    }
  ASSERT_GT(t_lift, 1.0) << "the deck was meant to lift a wheel in mid-run";
  const char* side = spring == 1 ? "B_left" : spring == 3 ? "B_right" : spring == 7 ? "A_left" : "A_right";

  // unfiltered, at the instant: the load reaches 0 first at the separation
  const CriterionResult& lift = r.results[2];
  EXPECT_FALSE(lift.pass);
  EXPECT_EQ(lift.worst, 0.0);
  EXPECT_EQ(lift.instance, std::string("wheel_load_ratio.") + side);
  EXPECT_NEAR(lift.t_s, t_lift, 0.5 * m.deltat);
  EXPECT_NEAR(lift.distance_ft, t_lift * mph_to_ft_per_s(v), 1e-9);

  // the Part 238 form (25 Hz, held over 5 ft) fails too, within a window of the lift
  const CriterionResult& wheel = r.results[0];
  EXPECT_FALSE(wheel.pass);
  EXPECT_LT(wheel.worst, 0.1);
  EXPECT_LT(wheel.margin, 0.0);
  const double window_s = 5.0 / mph_to_ft_per_s(v);
  EXPECT_GT(wheel.t_s, t_lift - 2.0 * window_s);

  // the listing table and criteria.json say FAIL
  EXPECT_NE(criteria_table(r).find("FAIL"), std::string::npos);
  EXPECT_EQ(criteria_json(r)["criteria"][2]["verdict"], "FAIL");
  EXPECT_EQ(criteria_json(r)["failures"], r.failures());
}

TEST(CriteriaEvaluator, ReportsWhatTheModelDoesNotGive) {
  const Input in = jointed(16.0, 0.5);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  const CriteriaSet set = parse_criteria(
      "[[criterion]]\nid = \"x\"\nquantity = \"single_wheel_lv\"\nstat = \"max\"\npass_if = \"<=\"\nlimit = 1\n", "x.toml");
  CriteriaEvaluator ev(set, m, m.deltat, 0.0);
  const CriteriaReport r = ev.finish();
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_FALSE(r.results[0].available);
  EXPECT_EQ(r.results[0].why, "FRATX1 does not give \"single_wheel_lv\"");
  EXPECT_TRUE(r.all_pass());
}

TEST(CriteriaEvaluator, ErrorsAtTheCriterion) {
  const Input in = jointed(16.0, 0.5);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  auto msg = [&](const std::string& text, double speed) {
    try {
      CriteriaEvaluator ev(parse_criteria(text, "e.toml"), m, m.deltat, speed);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "[[criterion]]\nid = \"w\"\nquantity = \"wheel_load_ratio\"\nstat = \"min\"\npass_if = \">\"\nlimit = 0.1\n";
  EXPECT_EQ(msg(head + "window = { distance_ft = 5 }\n", 0.0),
            "e.toml:1:1: group criterion w, variable window: a window of 5 ft needs the run's speed (give "
            "--speed-mph, or use RECSIN jointed-track inputs)");
  EXPECT_EQ(msg(head + "filter = { type = \"lowpass\", cutoff_Hz = 150 }\n", 10.0),
            "e.toml:1:1: group criterion w, variable filter: the cutoff 150 Hz is not inside (0, 100 Hz), the "
            "Nyquist frequency 1/(2 DELTAT) (DELTAT = 0.005 s)");
}

TEST(CriteriaEvaluator, ImpliedSpeedIsTwoRailLengthsPerPeriod) {
  const Input in = jointed(16.0, 0.5);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  EXPECT_NEAR(implied_speed_ft_per_s(m), mph_to_ft_per_s(16.0), 1e-9);
}

TEST(CriteriaEvaluator, ThreeSetsTogetherGiveEachSetsOwnResultsBitForBit) {
  // the three shipped sets judged by one evaluator (as a study's case judges them: filters
  // and signals shared) and each by its own, all fed by one integration of the example at
  // 20 mph with 0.9 in joints, where a wheel lifts and criteria fail and keep their signals
  const double v = 20.0;
  const Input in = jointed(v, 0.9);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  std::vector<CriteriaSet> sets;
  CriteriaSet all;
  all.name = "all";
  for (const char* name : {"fra-part238-appendix-c", "aar-chapter-xi", "fra-213-333"}) {
    sets.push_back(load_criteria(name));
    all.criteria.insert(all.criteria.end(), sets.back().criteria.begin(), sets.back().criteria.end());
  }
  std::vector<CriteriaEvaluator> evs;
  evs.emplace_back(all, m, m.deltat, mph_to_ft_per_s(v));
  for (const CriteriaSet& s : sets) evs.emplace_back(s, m, m.deltat, mph_to_ft_per_s(v));
  for (CriteriaEvaluator& e : evs) e.judge_from(m.input.contrl.startm);
  class Feeds final : public StepObserver {
   public:
    explicit Feeds(std::vector<CriteriaEvaluator>& e) : e_(e) {}
    void on_frame(long, const FrameView& f) override {
      for (CriteriaEvaluator& e : e_) e.push(f);
    }
    std::vector<CriteriaEvaluator>& e_;
  } feed(evs);
  Simulator sim(m);
  feed.on_frame(0, sim.frame());
  ASSERT_TRUE(sim.advance_to(m.n_steps, feed));

  const CriteriaReport together = evs[0].finish();
  ASSERT_EQ(together.results.size(), 9u);
  std::size_t k = 0, failing = 0;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const CriteriaReport alone = evs[s + 1].finish();
    for (const CriterionResult& a : alone.results) {
      const CriterionResult& t = together.results[k++];
      ASSERT_TRUE(a.available) << a.id << ": " << a.why;
      EXPECT_EQ(t.id, a.id);
      EXPECT_EQ(t.instance, a.instance) << a.id;
      EXPECT_EQ(t.worst, a.worst) << a.id;
      EXPECT_EQ(t.margin, a.margin) << a.id;
      EXPECT_EQ(t.margin_fraction, a.margin_fraction) << a.id;
      EXPECT_EQ(t.pass, a.pass) << a.id;
      EXPECT_EQ(t.t_s, a.t_s) << a.id;
      EXPECT_EQ(t.window_start, a.window_start) << a.id;
      EXPECT_EQ(t.window_samples, a.window_samples) << a.id;
      EXPECT_EQ(t.statistic, a.statistic) << a.id;
      EXPECT_EQ(t.signal, a.signal) << a.id;
      EXPECT_EQ(a.signal.empty(), a.pass) << a.id;  // a failing criterion keeps its signal
      if (!a.pass) ++failing;
    }
  }
  EXPECT_GT(failing, 0u);
}
