// Lazy cases, interruption and --resume, and the study's garbage-in checks.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"
#include "support/study.hpp"

namespace frate {
namespace {


using frate::testing::study_error;

const char* k_metric = "[[metric]]\nkind = \"separations\"\n";

TEST(SweepLazyCases, TheSourceGivesTheExpandedCasesInAnyOrder) {
  for (const std::string design : {"grid", "zip", "random"}) {
    std::string text = "design = \"" + design + "\"\n";
    if (design == "random") text += "samples = 7\nseed = 3\n[variables]\nFFSB = { uniform = [1, 2] }\n"
                                    "\"K(4)\" = { normal = [5, 1] }\n";
    else if (design == "zip") text += "[variables]\nFFSB = [1, 2, 3]\n\"K(4)\" = [4, 5, 6]\n";
    else text += "[variables]\nFFSB = [1, 2, 3]\n\"K(4)\" = [4, 5]\n";
    const Study s = parse_study(text + k_metric, "s.toml");
    const std::vector<Case> all = expand_cases(s);
    const CaseSource src(s);
    ASSERT_EQ(src.size(), all.size()) << design;
    for (std::size_t i = all.size(); i-- > 0;) {  // backwards: the random design replays
      const Case c = src.at(i);
      EXPECT_EQ(c.id, all[i].id);
      EXPECT_EQ(c.values, all[i].values) << design << " case " << i;
    }
  }
}

TEST(SweepLazyCases, ATenMillionCaseGridCostsNothingUpFront) {
  const Study s = parse_study("[variables]\nFFSB = \"1:1000:1\"\n\"K(4)\" = \"1:10000:1\"\n" + std::string(k_metric),
                              "s.toml");
  const CaseSource src(s);
  ASSERT_EQ(src.size(), 10'000'000u);
  const Case last = src.at(src.size() - 1);
  EXPECT_EQ(last.id, 10'000'000);
  EXPECT_EQ(last.values, (std::vector<double>{1000.0, 10000.0}));
  EXPECT_EQ(src.at(10000).values, (std::vector<double>{2.0, 1.0}));  // the last variable fastest
}

TEST(SweepStudyChecks, NonFiniteNumbersAndBooleansForNumbersAreRefused) {
  EXPECT_EQ(study_error("[variables]\nFFSB = [1, inf]\n" + std::string(k_metric)),
            "s.toml:2:12: group variables, variable FFSB: expected a finite number, got inf");
  EXPECT_EQ(study_error("[set]\nSTOPTM = nan\n" + std::string(k_metric)),
            "s.toml:2:10: group set, variable STOPTM: expected a finite number, got nan");
  EXPECT_EQ(study_error("[track]\nspeed_mph = true\n" + std::string(k_metric)),
            "s.toml:2:13: group track, variable speed_mph: expected a number, got a boolean (true / false)");
  // [set] STOPTM = true parses (the study file knows no types) but is marked a boolean
  const Study s = parse_study("[set]\nSTOPTM = true\nDEBUG = false\n" + std::string(k_metric), "s.toml");
  ASSERT_EQ(s.settings.size(), 2u);
  EXPECT_TRUE(s.settings[0].boolean);
  EXPECT_EQ(s.settings[0].line, 2);
}

TEST(SweepResume, StudyCsvReadsBackAndACutRowIsDropped) {
  const Study s = parse_study("[variables]\nFFSB = [1, 2, 3]\n[[metric]]\nkind = \"separations\"\n"
                              "[[metric]]\nkind = \"min_wheel_load\"\n",
                              "s.toml");
  const CaseSource src(s);
  const CaseResult ok{2, CaseStatus::ok, "", {3.0, 0.1 + 0.2}};
  const CaseResult bad{1, CaseStatus::blow_up, "numerical failure, \"here\"\nnext line", {}};
  const std::vector<MetricInfo> info{{"separations", "", "-", ""}, {"min_wheel_load", "", "-", ""}};
  std::string text = study_csv_header(s, info) + study_csv_row(s, src.at(1), &ok) + study_csv_row(s, src.at(0), &bad);
  text += "3,3,1,";  // cut short by the interruption
  const auto back = read_study_csv_results(text, "study.csv", s, info, src);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].id, 1);
  EXPECT_EQ(back[0].status, CaseStatus::blow_up);
  EXPECT_EQ(back[0].message, bad.message);
  EXPECT_EQ(back[1].id, 2);
  EXPECT_EQ(back[1].metrics, ok.metrics);  // exact: the shortest form reads back
  // the rows written again are the rows read
  EXPECT_EQ(study_csv_row(s, src.at(1), &back[1]), study_csv_row(s, src.at(1), &ok));
}

TEST(SweepResume, AnotherStudysCsvIsRefused) {
  const Study s = parse_study("[variables]\nFFSB = [1, 2]\n" + std::string(k_metric), "s.toml");
  const CaseSource src(s);
  const std::vector<MetricInfo> info{{"separations", "", "-", ""}};
  try {
    (void)read_study_csv_results("case,K(4),separations,status,message\n", "out/study.csv", s, info, src);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "out/study.csv:1: this study.csv is not this study's (its header \"case,K(4),separations,status,"
                 "message\" differs from \"case,FFSB [lb],separations [-],status,me\"); remove it, or give another "
                 "--out folder");
  }
  try {
    (void)read_study_csv_results(study_csv_header(s, info) + "2,7,0,ok,\n", "out/study.csv", s, info, src);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "out/study.csv:2: case 2 has FFSB = 7 here but 2 in this study");
  }
}


std::vector<Case> numbered(int n) {
  std::vector<Case> v;
  for (int i = 1; i <= n; ++i) v.push_back({i, {static_cast<double>(i)}});
  return v;
}

TEST(SweepFailedStatus, AMetricThatIsNotFiniteFailsTheCase) {
  const CaseRunner nan_runner = [](const Case&) {
    return std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()};
  };
  const CaseResult r = run_one_case({1, {}}, nan_runner);
  EXPECT_EQ(r.status, CaseStatus::failed);
  EXPECT_EQ(r.message, "metric 2 of 2 is nan, not a finite number");
  EXPECT_TRUE(r.metrics.empty());
  EXPECT_EQ(case_status_name(CaseStatus::failed), "failed");
}

TEST(SweepResume, SkippedCasesDoNotRunAndACancelStopsNewOnes) {
  const Study s = parse_study("[variables]\nFFSB = \"1:40:1\"\n" + std::string(k_metric), "s.toml");
  const CaseSource src(s);
  std::atomic<int> calls{0};
  const CaseRunner runner = [&](const Case& c) {
    ++calls;
    return std::vector<double>{c.values[0]};
  };
  SweepHooks hooks;
  hooks.skip = [](int id) { return id % 2 == 0; };
  std::vector<int> seen;
  hooks.finished = [&](const CaseResult& r) { seen.push_back(r.id); };
  const auto r = run_case_source(src, runner, 3, {}, hooks);
  ASSERT_EQ(r.size(), 20u);
  EXPECT_EQ(calls.load(), 20);
  EXPECT_EQ(seen.size(), 20u);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i].id, static_cast<int>(2 * i + 1));  // case order

  std::atomic<bool> cancel{true};
  SweepHooks stop;
  stop.cancel = &cancel;
  EXPECT_TRUE(run_case_source(src, runner, 2, {}, stop).empty());
}

TEST(SweepFailedStatus, TheOldPoolStillRunsEveryCase) {
  const CaseRunner one = [](const Case& c) { return std::vector<double>{c.values[0]}; };
  EXPECT_EQ(run_cases(numbered(5), one, 2).size(), 5u);
}

}  // namespace
}  // namespace frate
