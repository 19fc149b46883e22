// The run session's rules as a library call (issue 22 item 5), the device check of
// AtomicFile and the study check of --resume.

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "frate/atomic_file.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/run_command.hpp"
#include "frate/run_session.hpp"
#include "frate/sweep.hpp"
#include "frate/variables.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("frate_session_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const frate::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(RunSession, FratesOutputNamesCoverEveryCommand) {
  for (const char* n : {"listing.txt", "summary.json", "study.csv", "study.check", "metric_peak_3.4.svg", "regime.csv",
                        "margin_x.png", "modes.json", "fresp_zi3.csv", "converge.svg", "events.csv", "plots"})
    EXPECT_TRUE(frate::is_frate_output_name(n)) << n;
  for (const char* n : {"notes.txt", "deck.nml", "metric_", "fresp.csv", "study.toml"})
    EXPECT_FALSE(frate::is_frate_output_name(n)) << n;
}

TEST(RunSession, AUsedFolderNeedsForceWhichRemovesFratesOutputsOnly) {
  const fs::path d = fresh("used");
  std::ofstream(d / "summary.json") << "{}\n";
  std::ofstream(d / "margin_a.png") << "x";
  std::ofstream(d / "mine.txt") << "mine\n";
  frate::RunSession plain("modes", d, false);
  EXPECT_EQ(input_error_of([&] { plain.prepare(); }),
            d.string() + ": the folder holds another run's outputs (summary.json, margin_a.png); give --force to "
                         "replace them, or choose another --out folder");
  frate::RunSession forced("modes", d, true);
  forced.prepare();
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "margin_a.png"));
  EXPECT_TRUE(fs::exists(d / "mine.txt"));
  fs::remove_all(d);
}

TEST(RunSession, KeptNamesSurviveAndAnInputIsNeverAnOutput) {
  const fs::path d = fresh("keep");
  std::ofstream(d / "study.csv") << "id\n";
  std::ofstream(d / "study.json") << "{}\n";
  frate::RunSession resume("sweep", d, true);
  resume.keep("study.csv");
  resume.prepare();
  EXPECT_TRUE(fs::exists(d / "study.csv"));
  EXPECT_FALSE(fs::exists(d / "study.json"));

  // the deck under an output name, refused even with force
  std::ofstream(d / "events.csv") << "$CONTRL $\n";
  frate::RunSession s("reference", d, true);
  s.add_input((d / "events.csv").string());
  EXPECT_NE(input_error_of([&] { s.prepare(); }).find("is this input file: frate never overwrites an input"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { (void)s.path("events.csv"); }).find("is this input file"), std::string::npos);
  EXPECT_EQ(std::ifstream(d / "events.csv").get(), '$');
  fs::remove_all(d);
}

TEST(RunSession, TheSummaryRecordsStatusSignalAndMissingPlots) {
  frate::RunSession s("run", "", false);
  s.plots_missing("no helper");
  s.plots_missing("a later reason is not kept");
  nlohmann::json j;
  s.stamp(j, frate::RunStatus::complete);
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["plots"]["missing"], true);
  EXPECT_EQ(j["plots"]["why"], "no helper");
  EXPECT_FALSE(j.contains("interrupted_by"));
  EXPECT_EQ(s.exit_code(frate::RunStatus::complete, 4), 4);
  EXPECT_EQ(s.exit_code(frate::RunStatus::failed, 0), 3);
  EXPECT_EQ(s.exit_code(frate::RunStatus::interrupted, 0), 130);  // no signal yet: as for SIGINT
}

TEST(RunSession, AnExistingFileIsReplacedOnlyWhenFrateWroteItAndWithForce) {
  const fs::path d = fresh("file");
  std::ofstream(d / "deck.nml") << "$CONTRL $\n";
  std::ofstream(d / "t.csv") << "# frate track random: class 4\n";
  frate::RunSession plain("track random", "", false), forced("track random", "", true);
  EXPECT_NE(input_error_of([&] { forced.prepare_file(d / "deck.nml", "# frate track random: "); })
                .find("the file exists and frate track random did not write it"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { plain.prepare_file(d / "t.csv", "# frate track random: "); }).find("give --force"),
            std::string::npos);
  forced.prepare_file(d / "t.csv", "# frate track random: ");
  forced.prepare_file(d / "new.csv", "# frate track random: ");
  EXPECT_EQ(input_error_of([&] { forced.prepare_file("/dev/null", "#"); }),
            "/dev/null: variable --out: it is a character device, not a regular file: frate writes regular files only");
  fs::remove_all(d);
}

// frate run as a library call (run_command.hpp), which the Python module's run(out=) makes too:
// the files, summary.json stamped last, statistics over every step, the folder rule
TEST(RunSession, TheRunCommandWritesTheRunsFilesAndRefusesAUsedFolder) {
  const fs::path d = fresh("command");
  const std::string deck = std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml";  // summary.json hashes it
  frate::Input input = frate::read_input(deck);
  frate::set_variable(input, "STOPTM", 10.5);
  frate::set_variable(input, "DEBUG", 0.0);
  frate::validate(input);
  frate::RunCommandOptions o;
  o.deck = deck;
  o.out_dir = (d / "out").string();
  o.quiet = true;
  o.no_plots = true;
  std::ostringstream text;
  const frate::RunCommandResult r = frate::run_command(input, o, text);
  EXPECT_EQ(text.str(), "");  // quiet
  EXPECT_EQ(r.status, frate::RunStatus::complete);
  for (const char* f : {"listing.txt", "timehistory.csv", "summary.json"}) EXPECT_TRUE(fs::is_regular_file(d / "out" / f)) << f;
  EXPECT_EQ(r.summary->at("status"), "complete");
  // 201 steps from 9.5 to 10.5 s, 11 frames stored (every 20 steps)
  ASSERT_TRUE(r.statistics);
  EXPECT_EQ(r.statistics->steps, 201u);
  EXPECT_EQ(r.summary->at("statistics").at("steps"), 201);
  EXPECT_EQ(r.results.history.size(), 11u);
  EXPECT_NE(input_error_of([&] { (void)frate::run_command(input, o, text); }).find("holds another run's outputs"),
            std::string::npos);
  o.force = true;
  o.format = "hdf5";
  (void)frate::run_command(input, o, text);
  EXPECT_FALSE(fs::exists(d / "out" / "timehistory.csv"));  // the earlier run's, removed by force
  EXPECT_TRUE(fs::is_regular_file(d / "out" / "timehistory.h5"));
  fs::remove_all(d);
}

TEST(AtomicFile, ADeviceOrAFolderInTheWayIsRefusedAndLeftAlone) {
  try {
    frate::write_file_atomically("/dev/null", "x");
    FAIL() << "no IoError";
  } catch (const frate::IoError& e) {
    EXPECT_STREQ(e.what(), "cannot write /dev/null: it is a character device, not a regular file");
  }
  const fs::path d = fresh("atomicdir");
  fs::create_directories(d / "x");
  EXPECT_THROW(frate::write_file_atomically(d / "x", "x"), frate::IoError);
  EXPECT_TRUE(fs::is_directory(d / "x"));
  fs::remove_all(d);
}

TEST(StudyCheck, ResumeNamesTheFirstPartThatDiffersAndARowThatWasEdited) {
  const fs::path d = fresh("check");
  const std::string deck = FRATE_SOURCE_DIR "/examples/fradx1.nml";
  const std::string text = "design = \"grid\"\n[set]\nSTOPTM = 10.0\n[variables]\n\"K(4)\" = [1.0, 2.0]\n"
                           "[[metric]]\nkind = \"separations\"\n";
  const frate::Study study = frate::parse_study(text, "s.toml");
  const frate::CaseSource cases(study);
  const frate::StudyFingerprint f = frate::study_fingerprint(study, deck);
  std::vector<frate::CaseResult> rows{{1, frate::CaseStatus::ok, "", {3.0}}, {2, frate::CaseStatus::ok, "", {4.0}}};
  std::string check = frate::study_check_head(f);
  for (const auto& r : rows) check += frate::study_check_line(f, r.id, frate::study_csv_row(study, cases.at(r.id - 1), &r));

  // the same study: both rows kept; a row with no check line (killed between the appends): dropped
  auto kept = rows;
  frate::check_resumed_study(check, "study.check", f, study, cases, kept);
  EXPECT_EQ(kept.size(), 2u);
  kept = rows;
  frate::check_resumed_study(check.substr(0, check.rfind("row 2")), "study.check", f, study, cases, kept);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].id, 1);

  // an edited metric
  auto edited = rows;
  edited[1].metrics[0] = 5.0;
  EXPECT_NE(input_error_of([&] { frate::check_resumed_study(check, "study.check", f, study, cases, edited); })
                .find("study.csv's row of case 2 is not the one frate wrote"),
            std::string::npos);

  // a changed [set]
  std::string other = text;
  other.replace(other.find("10.0"), 4, "12.0");
  const frate::Study changed = frate::parse_study(other, "s.toml");
  const frate::StudyFingerprint g = frate::study_fingerprint(changed, deck);
  auto again = rows;
  EXPECT_NE(input_error_of([&] { frate::check_resumed_study(check, "study.check", g, changed, cases, again); })
                .find("study.check:3: the [set] differs from the one the folder was started with"),
            std::string::npos);
  fs::remove_all(d);
}

}  // namespace
