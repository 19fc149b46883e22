// The key acceptance test: the compat-1981 listing of the manual's example, scored
// by the manual's own frate-compare against every number Figs. 4.6-4.7 print.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "frate/compat.hpp"
#include "frate/listing.hpp"
#include "frate/run.hpp"
#include "model/fixtures.hpp"

namespace frate {
namespace {

/// Runs frate-compare on a listing; returns the number of agreeing values (-1 on failure).
int compare_score(const std::string& listing, const std::string& name, std::string* summary = nullptr) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/" + name + ".txt";
  const std::string out = dir + "/" + name + ".cmp";
  std::ofstream(path) << listing;
  const std::string cmd = std::string("python3 ") + FRATE_SHARED_DIR + "/tools/frate-compare " + path +
                          " --program FRATX1 > " + out + " 2>&1";
  (void)std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::smatch mt;
  if (!std::regex_search(text, mt, std::regex("(\\d+) of (\\d+) values agree"))) return -1;
  if (summary) *summary = mt.str(0);
  return std::stoi(mt.str(1));
}

TEST(ModelCompare, Compat1981ReproducesTheManualsPrintedNumbers) {
  const Input in = testing::fratx1_example();
  const CompatProfile cp = compat_profile(Fidelity::compat1981, Program::FRATX1);
  const Model m = build_model(in, cp);
  RunOptions o = default_run_options(in);
  Input short_run = in;
  short_run.contrl.stoptm = 0.02;  // the DEBUG window is 0..0.01
  const Model ms = build_model(short_run, cp);
  const Results r = run(ms, o);
  ASSERT_FALSE(r.failure.has_value());
  const std::string listing = "INPUT PARAMETERS FOR FRATX1, RUN NO. .11\n\n" + run_listing(ms, r);
  std::string summary;
  const int ok = compare_score(listing, "fratx1_1981", &summary);
  std::printf("frate-compare: %s\n", summary.c_str());
  EXPECT_GE(ok, 187) << summary;
  (void)m;
}

TEST(ModelCompare, DocumentedModeDiffersFromThePrintout) {
  // the documented model is not the 1981 program: its dampers act, so t=.005 differs
  Input in = testing::fratx1_example();
  in.contrl.stoptm = 0.02;
  const Model m = build_model(in, compat_profile(Fidelity::documented, Program::FRATX1));
  const Results r = run(m, default_run_options(in));
  ASSERT_FALSE(r.failure.has_value());
  const int ok = compare_score("INPUT PARAMETERS FOR FRATX1\n" + run_listing(m, r), "fratx1_doc");
  EXPECT_GT(ok, 0);
  EXPECT_LT(ok, 187);
}

}  // namespace
}  // namespace frate
