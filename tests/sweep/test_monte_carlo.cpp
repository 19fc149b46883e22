// Monte Carlo studies (failure probabilities, their intervals, the stopping rule),
// continuation sweeps and one integration per case.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "frate/criteria.hpp"
#include "frate/errors.hpp"
#include "frate/model.hpp"
#include "frate/run_criteria.hpp"
#include "frate/sweep.hpp"
#include "support/study.hpp"
#include "frate/vehicle_registry.hpp"
#include "support/command.hpp"

namespace frate {
namespace {



namespace fs = std::filesystem;

const std::string k_deck = std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml";

using frate::testing::study_error;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// the batches in one process, on `jobs` threads
BatchedRun run_study(const Study& s, const CaseRunner& runner, int jobs, std::vector<CaseResult> earlier = {}) {
  const CaseSource cases(s);
  std::vector<bool> done(cases.size(), false);
  for (const CaseResult& r : earlier) done[static_cast<std::size_t>(r.id) - 1] = true;
  SweepHooks hooks;
  hooks.skip = [&](int id) { return done[static_cast<std::size_t>(id) - 1]; };
  return run_batches(
      s, {}, cases, earlier,
      [&](std::size_t lo, std::size_t hi) {
        SweepHooks h = hooks;
        h.begin = lo;
        h.end = hi;
        return run_case_source(cases, runner, jobs, {}, h);
      },
      [](int v) { return v; }, nullptr);
}

// ---------------------------------------------------------------------------
// the laws and the interval (oracle: SciPy 1.10, scipy.stats)

TEST(MonteCarloLaws, QuantilesAgreeWithScipy) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);      // norm.ppf(0.975)
  EXPECT_NEAR(normal_quantile(0.3), -0.5244005127080409, 1e-14);      // norm.ppf(0.3)
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);     // norm.ppf(1e-10)
  EXPECT_NEAR(normal_cdf(normal_quantile(0.123456)), 0.123456, 1e-15);
  Distribution t;  // truncnorm.ppf(0.5, -1, 2)
  t.kind = Distribution::Kind::normal;
  t.a = 0.0;
  t.b = 1.0;
  t.truncated = true;
  t.lo = -1.0;
  t.hi = 2.0;
  EXPECT_NEAR(t.quantile(0.5), 0.17116391801782455, 1e-13);
  EXPECT_GE(t.quantile(1e-17), -1.0);
  EXPECT_LE(t.quantile(1.0 - 1e-16), 2.0);
  Distribution ln;  // mean 2, sd 0.5: lognorm.ppf(0.9, s, scale) with s² = ln(1 + 0.25²)
  ln.kind = Distribution::Kind::lognormal;
  ln.a = 2.0;
  ln.b = 0.5;
  EXPECT_NEAR(ln.quantile(0.9), 2.6601416248983387, 1e-13);
  Distribution tri;  // triang.ppf(0.3, c=0.25, loc=1, scale=4)
  tri.kind = Distribution::Kind::triangular;
  tri.a = 1.0;
  tri.b = 2.0;
  tri.c = 5.0;
  EXPECT_NEAR(tri.quantile(0.3), 2.1017246507621126, 1e-14);
  EXPECT_NEAR(tri.cdf(tri.quantile(0.8)), 0.8, 1e-14);
}

TEST(MonteCarloLaws, ClopperPearsonAgreesWithScipyBetaQuantiles) {
  // beta.ppf(0.025, k, n-k+1) and beta.ppf(0.975, k+1, n-k)
  struct Row {
    long k, n;
    double lo, hi;
  };
  for (const Row& r : {Row{0, 50, 0.0, 0.07112173646419764}, Row{3, 50, 0.01254858783533406, 0.16548194660377288},
                       Row{50, 50, 0.9288782635358024, 1.0}, Row{17, 200, 0.050295918630257286, 0.13260516582955234},
                       Row{1, 10, 0.0025285785444617848, 0.4450161170281954}}) {
    const Interval i = clopper_pearson(r.k, r.n);
    EXPECT_NEAR(i.lower, r.lo, 1e-12) << r.k << " of " << r.n;
    EXPECT_NEAR(i.upper, r.hi, 1e-12) << r.k << " of " << r.n;
  }
  std::vector<double> v{3, 1, 4, 1, 5, 9, 2, 6};  // numpy.quantile(v, [.05, .25, .5, .75, .95])
  const double want[] = {1.0, 1.75, 3.5, 5.25, 7.95};
  for (std::size_t q = 0; q < 5; ++q) EXPECT_NEAR(quantile_type7(v, k_exceedance_quantiles[q]), want[q], 1e-12);
}

TEST(MonteCarloDesign, StudyFileErrorsNameTheKey) {
  const std::string metric = "[[metric]]\nkind = \"separations\"\n";
  EXPECT_EQ(study_error("design = \"monte_carlo\"\nsamples = 5\n[variables]\nX = { normal = [1, 2], truncate = [3, 2] }\n" +
                       metric),
            "s.toml:4:35: group variables, variable X: truncate needs low < high");
  EXPECT_EQ(study_error("design = \"monte_carlo\"\nsamples = 5\n[variables]\nX = { gamma = [1, 2] }\n" + metric),
            "s.toml:4:7: group variables, variable X: unknown distribution \"gamma\" (uniform, normal, lognormal, "
            "triangular)");
  EXPECT_EQ(study_error("design = \"monte_carlo\"\nsamples = 5\n[variables]\nX = { triangular = [1, 2] }\n" + metric),
            "s.toml:4:20: group variables, variable X: triangular takes three numbers");
  EXPECT_EQ(study_error("until = { half_width = 0.01 }\n" + metric),
            "s.toml:1:9: variable until: a stopping rule needs design = \"monte_carlo\"");
  EXPECT_EQ(study_error("design = \"monte_carlo\"\nsamples = 5\nuntil = { width = 0.01 }\n" + metric),
            "s.toml:3:11: group until, variable width: unknown key (half_width, batch)");
  EXPECT_EQ(study_error("design = \"monte_carlo\"\nsamples = 5\n[track]\nspeed_mph = 40\nrandom = { class = 7, length_ft = 100 }\n" +
                       metric),
            "s.toml:5:20: group track, variable random.class: expected an FRA track class 1..6");
  EXPECT_EQ(study_error("[track]\nspeed_mph = 40\nrandom = { class = 4, length_ft = 100 }\n" + metric),
            "s.toml: group track, variable random: a random track per case needs design = \"monte_carlo\"");
  EXPECT_EQ(study_error("design = \"continuation\"\n[variables]\nFFSB = [1, 2]\n" + metric),
            "s.toml: group variables, variable FFSB: a continuation design varies speed_mph alone, on jointed track "
            "(no track file)");
}

TEST(MonteCarloDesign, CasesAreRealisationsTimesTheSpeedsAndAnyCaseCanBeMadeAlone) {
  const Study s = parse_study(R"t(
design = "monte_carlo"
samples = 6
seed = 9
[track]
random = { class = 4, length_ft = 1000 }
[variables]
speed_mph = [30, 40, 50]
FFSB = { lognormal = [2000, 300] }
[[metric]]
kind = "separations"
)t", "mc.toml");
  EXPECT_EQ(grid_points(s), 3u);
  const auto all = expand_cases(s);
  ASSERT_EQ(all.size(), 18u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::size_t r = i / 3;
    EXPECT_EQ(all[i].values[0], (std::vector<double>{30, 40, 50})[i % 3]);
    // a realisation's car and track are the same at every speed
    EXPECT_EQ(all[i].values[1], all[3 * r].values[1]);
    EXPECT_EQ(all[i].track_seed, realisation_track_seed(9, r));
    EXPECT_GT(all[i].values[1], 0.0);
  }
  EXPECT_NE(all[0].track_seed, all[3].track_seed);
  EXPECT_NE(all[0].values[1], all[3].values[1]);
  const CaseSource src(s);  // case 14 alone, without the others
  EXPECT_EQ(src.at(13).values, all[13].values);
  EXPECT_EQ(study_csv_header(s, describe_metrics(s, vehicle_kind_id("FRATX1"))),
            "case,speed_mph [mph],FFSB [lb],track_seed,separations [-],status,message\n");
}

TEST(MonteCarloDesign, LatinHypercubePutsOneDrawInEachStratumOfEachBatch) {
  const Study s = parse_study(R"t(
design = "monte_carlo"
sampling = "latin_hypercube"
samples = 25
until = { half_width = 0.001, batch = 10 }
[variables]
U = { uniform = [0, 1] }
V = { normal = [0, 1] }
[[metric]]
kind = "separations"
fail_above = 0
)t", "lhs.toml");
  const auto all = expand_cases(s);
  for (std::size_t b0 : {0u, 10u, 20u}) {
    const std::size_t size = std::min<std::size_t>(10, 25 - b0);
    std::vector<int> hits_u(size, 0), hits_v(size, 0);
    for (std::size_t i = b0; i < b0 + size; ++i) {
      ++hits_u[static_cast<std::size_t>(all[i].values[0] * static_cast<double>(size))];
      ++hits_v[static_cast<std::size_t>(normal_cdf(all[i].values[1]) * static_cast<double>(size))];
    }
    EXPECT_EQ(hits_u, std::vector<int>(size, 1)) << "batch from " << b0;
    EXPECT_EQ(hits_v, std::vector<int>(size, 1)) << "batch from " << b0;
  }
}

// ---------------------------------------------------------------------------
// an analytic case: X ~ N(0, 1), failing above z, so P = 1 − Φ(z) exactly

Study threshold_study(std::uint64_t seed, int samples, const std::string& extra = "") {
  return parse_study("design = \"monte_carlo\"\nsamples = " + std::to_string(samples) + "\nseed = " +
                         std::to_string(seed) + "\n" + extra +
                         "\n[variables]\nX = { normal = [0, 1] }\n[[metric]]\nkind = \"separations\"\n"
                         "fail_above = 1.2815515655446004\n",
                     "threshold.toml");
}

const CaseRunner k_identity = [](const Case& c) { return std::vector<double>{c.values[0]}; };

TEST(MonteCarloInterval, CoversTheExactFailureProbabilityAtItsRateOverRepeatedSeeds) {
  const double p = 1.0 - normal_cdf(1.2815515655446004);  // 0.1 (scipy: norm.sf = 0.10000000000000009)
  ASSERT_NEAR(p, 0.1, 1e-15);
  for (const char* sampling : {"", "sampling = \"latin_hypercube\""}) {
    int covered = 0, total = 0;
    double mean = 0.0;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) {
      const Study s = threshold_study(seed, 150, sampling);
      const BatchedRun b = run_study(s, k_identity, 1);
      const auto e = exceedance(s, {}, CaseSource(s), b.results, b.cases);
      ASSERT_EQ(e.size(), 1u);
      ASSERT_EQ(e[0].realisations, 150);
      covered += e[0].interval.lower <= p && p <= e[0].interval.upper;
      mean += e[0].probability;
      ++total;
    }
    const double rate = static_cast<double>(covered) / total;
    // Clopper-Pearson covers at least 95 %; 400 repeats put 3 sigma at 3.3 %
    EXPECT_GE(rate, 0.95 - 0.033) << sampling;
    // an interval that always covers is too wide, for independent draws; a Latin hypercube
    // stratifies X itself here, so its count of failures hardly varies and the binomial
    // interval covers every time
    if (*sampling == '\0') {
      EXPECT_LE(rate, 0.995);
    }
    EXPECT_NEAR(mean / total, p, 0.005) << sampling;  // unbiased: 3 sigma of the mean of 400 is 0.0037
  }
}

TEST(MonteCarloInterval, TheStoppingRuleStopsAtTheFirstNarrowBatchWhateverTheThreads) {
  const Study s = threshold_study(3, 100000, "until = { half_width = 0.02, batch = 50 }");
  const BatchedRun one = run_study(s, k_identity, 1);
  const BatchedRun three = run_study(s, k_identity, 3);
  ASSERT_TRUE(one.complete);
  EXPECT_TRUE(one.stopped_early);
  EXPECT_EQ(one.cases % 50, 0u);
  EXPECT_GT(one.cases, 500u);    // 1.96·sqrt(0.09/n) <= 0.02 near n = 860
  EXPECT_LT(one.cases, 1500u);
  EXPECT_EQ(one.results.size(), one.cases);
  const CaseSource src(s);
  const auto e = exceedance(s, {}, src, one.results, one.cases);
  EXPECT_LE(e[0].interval.half_width(), 0.02);
  EXPECT_GT(exceedance(s, {}, src, one.results, one.cases - 50)[0].interval.half_width(), 0.02);
  ASSERT_EQ(three.cases, one.cases);
  for (std::size_t i = 0; i < one.results.size(); ++i) EXPECT_EQ(three.results[i].metrics, one.results[i].metrics);

  // interrupted after 7 cases, then resumed: the same cases, the same stop
  std::vector<CaseResult> earlier(one.results.begin(), one.results.begin() + 7);
  earlier.erase(earlier.begin() + 3);  // and one lost in the middle
  const BatchedRun resumed = run_study(s, k_identity, 2, earlier);
  ASSERT_EQ(resumed.cases, one.cases);
  for (std::size_t i = 0; i < one.results.size(); ++i) EXPECT_EQ(resumed.results[i].metrics, one.results[i].metrics);
}

TEST(MonteCarloInterval, AnInterruptedBatchIsNotJudged) {
  const Study s = threshold_study(3, 1000, "until = { half_width = 0.02, batch = 50 }");
  const CaseSource cases(s);
  std::atomic<bool> cancel{false};
  int calls = 0;
  const BatchedRun b = run_batches(
      s, {}, cases, {},
      [&](std::size_t lo, std::size_t hi) {
        SweepHooks h;
        h.begin = lo;
        h.end = ++calls == 2 ? lo + 10 : hi;  // the second batch cut short
        if (calls == 2) cancel = true;
        return run_case_source(cases, k_identity, 1, {}, h);
      },
      [](int v) { return v; }, &cancel);
  EXPECT_FALSE(b.complete);
  EXPECT_EQ(b.results.size(), 60u);
  EXPECT_EQ(calls, 2);
}

// ---------------------------------------------------------------------------
// through the engine

Study random_track_study(int track_class) {
  return parse_study(R"t(
design = "monte_carlo"
samples = 400
seed = 11
until = { half_width = 0.1, batch = 20 }
[set]
DEBUG = false
STARTM = 1.0
STOPTM = 5.0
[track]
speed_mph = 40
random = { class = )t" + std::to_string(track_class) + R"t(, length_ft = 400 }
[variables]
FFSB = { normal = [2000, 300], truncate = [1000, 3000] }
[[metric]]
kind = "criteria"
set = ")t" + std::string(FRATE_SOURCE_DIR) + R"t(/tests/sweep/wheel_load_80.toml"
)t", "class.toml");
}

TEST(MonteCarloEngine, WheelLoadFailsMoreOftenOnClass4ThanOnClass6At40MphAndTheRuleStops) {
  const Input base = read_input(k_deck);
  double p[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const Study s = random_track_study(k == 0 ? 4 : 6);
    const std::vector<MetricInfo> infos = describe_metrics(s, base.program);
    const BatchedRun b = run_study(s, make_case_runner(base, s), 2);
    ASSERT_TRUE(b.complete);
    EXPECT_TRUE(b.stopped_early) << "class " << (k == 0 ? 4 : 6) << ": " << b.cases << " realisations";
    EXPECT_LT(b.cases, 400u);
    const auto e = exceedance(s, infos, CaseSource(s), b.results, b.cases);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].not_ok, 0);
    EXPECT_LE(e[0].interval.half_width(), 0.1);
    p[k] = e[0].probability;
    // the worst wheel load's quantiles, in its unit, rise and sit either side of the limit as P says
    EXPECT_LT(e[0].quantiles[0], e[0].quantiles[4]);
    EXPECT_EQ(e[0].quantiles[2] < 0.8, e[0].probability > 0.5);
  }
  EXPECT_GT(p[0], p[1] + 0.2) << "class 4: " << p[0] << ", class 6: " << p[1];
}

TEST(MonteCarloEngine, TheOutputsHoldProbabilityCsvAndTheStop) {
  const Input base = read_input(k_deck);
  const Study s = random_track_study(6);
  const std::vector<MetricInfo> infos = describe_metrics(s, base.program);
  const BatchedRun b = run_study(s, make_case_runner(base, s), 2);
  CaseSource shown(s);
  shown.truncate(b.cases);
  const fs::path dir = fs::temp_directory_path() / "frate_mc_outputs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const StudyOutputs o = write_study_outputs(s, k_deck, infos, shown, b.results, dir.string(), true, false);
  ASSERT_EQ(o.exceedance.size(), 1u);
  const std::string csv = slurp(dir / "probability.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "metric,realisations,failures,not_ok,probability,lower95,upper95,half_width,q05,q25,q50,q75,q95");
  EXPECT_NE(csv.find("\nmargin(wheel_load_80)," + std::to_string(b.cases) + ",0,0,0,0,"), std::string::npos) << csv;
  const std::string json = slurp(dir / "study.json");
  EXPECT_NE(json.find("\"stopped_by_rule\": true"), std::string::npos);
  EXPECT_NE(json.find("\"interval\": \"Clopper-Pearson 95 %\""), std::string::npos);
  // study.csv read back (--resume) gives every result
  const auto back = read_study_csv_results(slurp(dir / "study.csv"), "study.csv", s, describe_metrics(s, vehicle_kind_id("FRATX1")), shown);
  ASSERT_EQ(back.size(), b.cases);
  EXPECT_EQ(back.back().metrics, b.results.back().metrics);
}

TEST(SweepOneIntegration, ThreeCriteriaSetsIntegrateEachCaseOnceAndGiveTheSeparateRunsMargins) {
  const Input base = read_input(k_deck);
  const std::string sets = R"t(
[[metric]]
kind = "criteria"
set = "fra-part238-appendix-c"
[[metric]]
kind = "criteria"
set = "aar-chapter-xi"
[[metric]]
kind = "criteria"
set = "fra-213-333"
[[metric]]
channel = "3.4"
stat = "peak"
[[metric]]
kind = "min_wheel_load"
)t";
  const Study s = parse_study("[set]\nDEBUG = false\nSTARTM = 1.0\nSTOPTM = 3.0\n[track]\njoints = \"staggered\"\n"
                              "[variables]\nspeed_mph = [16, 19]\n" + sets,
                              "three.toml");
  CaseRunCounters counters;
  const auto cases = expand_cases(s);
  const auto results = run_cases(cases, make_case_runner(base, s, nullptr, &counters), 2);
  EXPECT_EQ(counters.integrations.load(), 2);
  EXPECT_EQ(counters.statics.load(), 2);
  ASSERT_EQ(results[1].status, CaseStatus::ok) << results[1].message;

  // each set on its own integration (criteria::evaluate_run) gives the same margins
  const Input in = case_input(base, s, cases[1]);
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  std::size_t k = 0;
  for (const char* name : {"fra-part238-appendix-c", "aar-chapter-xi", "fra-213-333"}) {
    const criteria::CriteriaReport r = criteria::evaluate_run(criteria::load_criteria(name), m, 19.0 * 22.0 / 15.0);
    for (const criteria::CriterionResult& c : r.results) {
      ASSERT_LT(k, results[1].metrics.size());
      EXPECT_EQ(s.metrics[k].criterion, c.id);
      EXPECT_EQ(results[1].metrics[k], c.margin_fraction) << c.id;
      ++k;
    }
  }
}

TEST(MonteCarloCli, AnInterruptedStudyResumesToTheSameStudyCsvAndProbabilities) {
  const fs::path dir = fs::temp_directory_path() / "frate_mc_resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string study = std::string(FRATE_SOURCE_DIR) + "/tests/sweep/mpi_mc_study.toml";
  const auto run = [&](const std::string& out, const std::string& more) {
    return frate::testing::frate("sweep " + k_deck + " " + study + " --out " + (dir / out).string() +
                                 " --no-progress " + more);
  };
  const auto full = run("full", "--jobs 2");
  ASSERT_EQ(full.status, 0) << full.output;
  EXPECT_NE(full.output.find("realisations: the stopping rule's intervals are narrow enough"), std::string::npos)
      << full.output;
  EXPECT_NE(full.output.find("P(fail) margin(wheel_load_80) speed_mph=40: "), std::string::npos) << full.output;
  const std::string csv = slurp(dir / "full" / "study.csv");
  // what an interruption leaves: the header, the cases done (here the first 37) and a row cut short
  std::size_t at = 0;
  for (int line = 0; line < 38; ++line) at = csv.find('\n', at) + 1;
  fs::create_directories(dir / "part");
  {
    std::ofstream f(dir / "part" / "study.csv");
    f << csv.substr(0, at) << csv.substr(at, 20);
  }
  // and the study's check file as the interrupted run left it (--resume needs it)
  fs::copy_file(dir / "full" / "study.check", dir / "part" / "study.check");
  const auto resumed = run("part", "--jobs 1 --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("37 done before"), std::string::npos) << resumed.output;
  EXPECT_EQ(slurp(dir / "part" / "study.csv"), csv);
  EXPECT_EQ(slurp(dir / "part" / "probability.csv"), slurp(dir / "full" / "probability.csv"));
  EXPECT_GT(fs::file_size(dir / "full" / "probability_margin_wheel_load_80.svg"), 1000u);
}

// ---------------------------------------------------------------------------
// continuation

Study rock_and_roll_continuation() {
  std::string text = slurp(std::string(FRATE_SOURCE_DIR) + "/examples/rock_and_roll.toml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("design = \"grid\"", "design = \"continuation\"");
  replace("speed_mph = \"8:30:0.5\"", "speed_mph = \"10:28:1\"");  // a coarser grid
  return parse_study(text, "rock_and_roll.toml");
}

TEST(SweepContinuation, RockAndRollBranchesDifferInsideTheBandAndAgreeOutside) {
  const Input base = read_input(k_deck);
  const Study s = rock_and_roll_continuation();
  const CaseSource cases(s);
  ASSERT_EQ(cases.size(), 38u);
  EXPECT_EQ(study_csv_header(s, describe_metrics(s, vehicle_kind_id("FRATX1"))),
            "case,speed_mph [mph],branch,peak(3.4) [deg],p2p(3.4) [deg],min_wheel_load [-],separations [-],status,"
            "message\n");
  CaseRunCounters counters;
  const auto r = run_continuation(base, s, cases, {}, {}, &counters);
  ASSERT_EQ(r.size(), 38u);
  EXPECT_EQ(counters.integrations.load(), 38);
  auto peak = [&](double v, bool down) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case c = cases.at(i);
      if (c.values[0] == v && c.down == down) {
        EXPECT_EQ(r[i].status, CaseStatus::ok) << r[i].message;
        return r[i].metrics.at(0);
      }
    }
    ADD_FAILURE() << v;
    return 0.0;
  };
  // the hardening resonance: the way up stays on the large branch past 19 mph, the way down on the small one
  EXPECT_GT(peak(20, false), 2.0 * peak(20, true));
  EXPECT_GT(peak(20, false), 1.2);
  EXPECT_LT(peak(20, true), 0.8);
  // outside the band the two agree (the first case, from rest, left aside)
  for (double v : {11.0, 13.0, 15.0, 17.0, 23.0, 25.0, 27.0})
    EXPECT_NEAR(peak(v, false), peak(v, true), 0.03 * peak(v, false)) << v << " mph";

  // known cases are run but not reported, and the rest come out the same
  SweepHooks hooks;
  hooks.skip = [](int id) { return id <= 20; };
  const auto rest = run_continuation(base, s, cases, {}, hooks);
  ASSERT_EQ(rest.size(), 18u);
  EXPECT_EQ(rest.front().id, 21);
  EXPECT_EQ(rest.front().metrics, r[20].metrics);
}



}  // namespace
}  // namespace frate
