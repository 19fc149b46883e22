// frate run --criteria and frate regime through the command.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace fs = std::filesystem;
namespace {

using frate::testing::Outcome;
using frate::testing::slurp;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("frate_criteria_" + name);
  fs::remove_all(d);
  return d;
}

const std::string k_deck = FRATE_SOURCE_DIR "/examples/fradx1.nml";

}  // namespace

TEST(CriteriaCli, RunWritesTableJsonAndExitsFourOnlyWhenStrict) {
  const fs::path dir = fresh("run");
  fs::create_directories(dir);
  // a roll limit the example car exceeds (its carbody rolls 2.9 deg peak-to-peak)
  const fs::path set = dir / "tight.toml";
  std::ofstream(set) << "name = \"tight\"\n[[criterion]]\nid = \"roll\"\nsource = \"a test\"\n"
                        "quantity = \"carbody_roll\"\nwindow = { time_s = 100 }\nstat = \"p2p\"\n"
                        "pass_if = \"<=\"\nlimit = 1.0\n";
  const fs::path out = dir / "out";
  const Outcome a = frate::testing::frate("run " + k_deck + " --quiet --out " + out.string() + " --criteria " + set.string());
  EXPECT_EQ(a.status, 0) << a.output;
  const std::string listing = slurp(out / "listing.txt");
  EXPECT_NE(listing.find("SAFETY CRITERIA"), std::string::npos);
  EXPECT_NE(listing.find("FAIL"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "criteria.json"));
  EXPECT_EQ(j["failures"], 1);
  EXPECT_EQ(j["criteria"][0]["verdict"], "FAIL");
  EXPECT_GT(j["criteria"][0]["worst"].get<double>(), 1.0);
  EXPECT_NEAR(j["criteria"][0]["margin"].get<double>(), 1.0 - j["criteria"][0]["worst"].get<double>(), 1e-12);
  // no temporary left beside it
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().extension() == ".tmp", false) << e.path();

  const Outcome b = frate::testing::frate("run " + k_deck + " --quiet --out " + out.string() + " --criteria " + set.string() + " --strict --force");
  EXPECT_EQ(b.status, 4) << b.output;
  const Outcome c = frate::testing::frate("run " + k_deck + " --quiet --criteria fra-part238-appendix-c --strict");
  EXPECT_EQ(c.status, 0) << c.output;  // the example car passes Part 238
}

TEST(CriteriaCli, BadCriteriaFileIsAnInputError) {
  const fs::path dir = fresh("bad");
  fs::create_directories(dir);
  const fs::path set = dir / "bad.toml";
  std::ofstream(set) << "[[criterion]]\nid = \"x\"\nquantity = \"carbody_roll\"\nstat = \"p2p\"\npass_if = \"<>\"\nlimit = 1\n";
  const Outcome a = frate::testing::frate("run " + k_deck + " --quiet --criteria " + set.string());
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.output.find(set.string() + ":5:11: group criterion x, variable pass_if: \"<>\": expected"),
            std::string::npos)
      << a.output;
}

TEST(CriteriaCli, RegimeWritesAReport) {
  const fs::path out = fresh("regime");
  const Outcome a = frate::testing::frate("regime twist-roll " + k_deck + " --speeds 16:22:1 --depth 0.5 --quiet --out " + out.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("# twist-roll regime"), std::string::npos);
  EXPECT_NE(md.find("Critical speed"), std::string::npos);
  const std::string csv = slurp(out / "regime.csv");
  EXPECT_EQ(csv.substr(0, csv.find(',')), "speed_mph");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8);  // the header and 7 speeds
}
