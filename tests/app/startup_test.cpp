// The fast start (issue 11): the frate command maps no MPI, PLplot or cairo
// unless a picture is written; pictures come from the dlopen plugin; a plain
// frate under mpirun refuses and names frate_mpi.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "frate/pictures.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;

namespace {

using frate::testing::frate_with;
using frate::testing::Outcome;

// the shared objects the dynamic loader initialised (LD_DEBUG=libs "calling init:")
std::vector<std::string> loaded_libraries(const std::string& env, const std::string& args) {
  const Outcome o = frate_with("LD_DEBUG=libs " + env, args, "2>&1 >/dev/null");
  std::vector<std::string> libs;
  std::size_t at = 0;
  const std::string mark = "calling init: ";
  while ((at = o.output.find(mark, at)) != std::string::npos) {
    at += mark.size();
    const std::size_t end = o.output.find('\n', at);
    libs.push_back(o.output.substr(at, end - at));
  }
  return libs;
}

bool any_matches(const std::vector<std::string>& libs, const std::string& part) {
  for (const auto& l : libs)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

const std::string x1 = FRATE_SOURCE_DIR "/examples/fradx1.nml";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("frate_startup_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Startup, VersionAndRunMapOnlyTheRuntime) {
  for (const std::string& args : {std::string("--version"), "run " + x1}) {
    const auto libs = loaded_libraries("", args);
    ASSERT_FALSE(libs.empty()) << "LD_DEBUG gave nothing for " << args;
    for (const char* lib : {"libmpi", "libopen-", "hwloc", "plplot", "cairo", "pango", "tomlplusplus"})
      EXPECT_FALSE(any_matches(libs, lib)) << args << " loaded " << lib;
    // the C and C++ runtimes, fmt, and nothing else
    EXPECT_LE(libs.size(), 7u) << args;
  }
}

TEST(Startup, PlotsLoadThePlugin) {
  if (!frate::have_pictures()) GTEST_SKIP() << "no PLplot plugin: " << frate::pictures_unavailable_reason();
  const fs::path out = temp_dir("plots");
  const auto libs = loaded_libraries("", "run " + x1 + " --out " + out.string() + " --quiet");
  EXPECT_TRUE(any_matches(libs, "frate_plplot.so"));
  EXPECT_TRUE(any_matches(libs, "plplot"));
  EXPECT_TRUE(fs::exists(out / "plots" / "plot_01_vertical_z_input_motion.png"));
  fs::remove_all(out);
}

TEST(Startup, AMissingPluginIsNamedAndTheRunGoesOn) {
  const fs::path out = temp_dir("noplugin");
  const Outcome o = frate_with("FRATE_PLPLOT_PLUGIN=/nonexistent/frate_plplot.so", "run " + x1 + " --out " + out.string());
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("frate: no plots/: FRATE_PLPLOT_PLUGIN names /nonexistent/frate_plplot.so, which does "
                          "not exist"),
            std::string::npos)
      << o.output;
  EXPECT_TRUE(fs::exists(out / "timehistory.csv"));
  EXPECT_FALSE(fs::exists(out / "plots"));
  fs::remove_all(out);
}

TEST(Startup, PlainFrateUnderMpirunNamesFrateMpi) {
  const fs::path out = temp_dir("mpi");
  const Outcome o = frate_with("OMPI_COMM_WORLD_SIZE=2", "sweep " + x1 + " " FRATE_SOURCE_DIR
                               "/tests/sweep/mpi_study.toml --out " + out.string());
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_EQ(o.output, "frate: started by mpirun, but this command has no MPI: run frate_mpi under mpirun\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
