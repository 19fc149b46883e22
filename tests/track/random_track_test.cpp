// FRA-class random track: its Welch PSD against the formula, its variance against the
// PSD's integral, for every class; the same seed gives the same bytes; joints.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "frate/dsp.hpp"
#include "frate/errors.hpp"
#include "frate/track_random.hpp"
#include "support/errors.hpp"

namespace frate {
namespace {

constexpr double pi = 3.141592653589793;

using frate::testing::error_of;

// ∫ S dΩ over [a, b] (rad/ft), Simpson on a log grid
double integral(int c, TrackQuantity q, double a, double b) {
  const int n = 4000;
  const double la = std::log(a), lb = std::log(b), h = (lb - la) / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = std::exp(la + i * h);
    const double f = fra_psd_in2_per_rad_per_ft(c, q, w) * w;  // dΩ = Ω d(ln Ω)
    s += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
  }
  return s * h / 3.0;
}

TEST(TrackPsd, WelchOfWhiteNoiseIsFlatAndKeepsTheVariance) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;  // values need not be portable here
  std::vector<double> x(1 << 16);
  for (double& v : x) v = 2.0 * n01(rng);
  const Spectrum s = welch_psd(x, 100.0, 1024);  // σ² = 4 at 100 Hz: 2σ²/fs = 0.08
  EXPECT_EQ(s.segments, 127);
  EXPECT_DOUBLE_EQ(s.df, 100.0 / 1024);
  double var = 0.0, mean_density = 0.0;
  for (std::size_t k = 0; k < s.density.size(); ++k) var += s.density[k] * s.df;
  for (std::size_t k = 10; k < 500; ++k) mean_density += s.density[k] / 490.0;
  EXPECT_NEAR(mean_density, 0.08, 0.08 * 0.02);
  EXPECT_NEAR(var, 4.0, 4.0 * 0.02);
  // a sine of amplitude a puts a²/2 into its bins
  std::vector<double> y(8192);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = 3.0 * std::sin(2 * pi * 12.5 * static_cast<double>(i) / 100.0);
  const Spectrum t = welch_psd(y, 100.0, 512);
  double p = 0.0;
  for (std::size_t k = 0; k < t.density.size(); ++k) p += t.density[k] * t.df;
  EXPECT_NEAR(p, 4.5, 4.5 * 1e-3);
  EXPECT_EQ(error_of([&] { welch_psd(y, 100.0, 4); }),
            "welch_psd: segment 4 must be 8..8192 (the signal's length) and the rate > 0, not 100");
}

TEST(TrackPsd, ClassTableAndUnits) {
  // class 4 surface at Ω = 1 rad/m (0.3048 rad/ft): 0.25·0.5376·0.8245²/(1·(1 + 0.8245²)) cm²/(rad/m)
  const double sm = 0.25 * 0.5376 * 0.8245 * 0.8245 / (1.0 + 0.8245 * 0.8245);
  EXPECT_NEAR(fra_psd_in2_per_rad_per_ft(4, TrackQuantity::surface, 0.3048), sm / 0.3048 / 6.4516, 1e-15);
  EXPECT_EQ(fra_class(6).a_a, 0.0339);
  EXPECT_EQ(error_of([] { fra_class(7); }), "frate track random: variable --class: FRA track class 7 is not one of 1..6");
}

// each class and quantity: mean Welch PSD over seeds within ±1.5 dB of the formula
// across the band, and the variance within 5 % of the PSD's integral over the band
TEST(TrackPsd, GeneratedTrackFollowsTheFraSpectraForEveryClass) {
  constexpr int seeds = 8;
  constexpr std::size_t segment = 4096;  // 2048 ft at 0.5 ft
  const std::array<TrackQuantity, 4> qs{TrackQuantity::surface, TrackQuantity::crosslevel, TrackQuantity::alignment,
                                        TrackQuantity::gauge};
  for (int c = 1; c <= 6; ++c) {
    RandomTrackSpec sp;
    sp.track_class = c;
    sp.length_ft = 20000.0;
    std::array<std::vector<double>, 4> mean_psd;
    std::array<double, 4> mean_var{};
    std::vector<double> freq;
    for (int seed = 1; seed <= seeds; ++seed) {
      sp.seed = static_cast<std::uint64_t>(seed);
      const TrackGeometry g = random_track(sp);
      for (std::size_t q = 0; q < 4; ++q) {
        const Spectrum s = welch_psd(g.columns[q], 1.0 / sp.spacing_ft, segment);
        if (mean_psd[q].empty()) mean_psd[q].assign(s.density.size(), 0.0);
        for (std::size_t k = 0; k < s.density.size(); ++k) mean_psd[q][k] += s.density[k] / seeds;
        freq = s.frequency;
        double m = 0.0, v = 0.0;
        for (double x : g.columns[q]) m += x;
        m /= static_cast<double>(g.columns[q].size());
        for (double x : g.columns[q]) v += (x - m) * (x - m);
        mean_var[q] += v / static_cast<double>(g.columns[q].size()) / seeds;
      }
    }
    const double w_lo = 2 * pi / sp.max_wavelength_ft, w_hi = 2 * pi / sp.min_wavelength_ft;
    for (std::size_t q = 0; q < 4; ++q) {
      const double want_var = integral(c, qs[q], w_lo, w_hi);
      EXPECT_NEAR(mean_var[q], want_var, 0.05 * want_var) << "class " << c << " quantity " << q;
      int checked = 0;
      for (std::size_t k = 0; k < freq.size(); ++k) {
        const double w = 2 * pi * freq[k];  // rad/ft
        // the band, less two Welch bins at each edge, where the window smears the cut-off
        const double bin = 2 * pi * (freq[1] - freq[0]);
        if (w < w_lo + 2 * bin || w > w_hi - 2 * bin) continue;
        const double got = mean_psd[q][k] / (2 * pi);  // per cycle/ft to per rad/ft
        const double want = fra_psd_in2_per_rad_per_ft(c, qs[q], w);
        const double db = 10 * std::log10(got / want);
        EXPECT_LT(std::fabs(db), 1.5) << "class " << c << " quantity " << q << " at " << 2 * pi / w << " ft";
        if (std::fabs(db) >= 1.5) break;
        ++checked;
      }
      EXPECT_GT(checked, 1000);
    }
  }
}

TEST(TrackRandom, TheSameSeedGivesTheSameBytes) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("frate_random_{}", ::getpid());
  std::filesystem::create_directories(dir);
  RandomTrackSpec sp;
  sp.track_class = 3;
  sp.length_ft = 2000.0;
  sp.seed = 42;
  write_track_csv(random_track(sp), (dir / "a.csv").string(), "class 3");
  write_track_csv(random_track(sp), (dir / "b.csv").string(), "class 3");
  sp.seed = 43;
  write_track_csv(random_track(sp), (dir / "c.csv").string(), "class 3");
  const auto slurp = [](const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  const std::string a = slurp(dir / "a.csv");
  EXPECT_EQ(a, slurp(dir / "b.csv"));
  EXPECT_NE(a, slurp(dir / "c.csv"));
  EXPECT_EQ(a.substr(0, a.find('\n', a.find('\n') + 1)),
            "# class 3\ndistance_ft,surface_in,crosslevel_in,alignment_in,gauge_in");
  // it reads back as a geometry file, to the written precision
  const TrackGeometry back = read_track_geometry((dir / "a.csv").string());
  sp.seed = 42;
  const TrackGeometry g = random_track(sp);
  ASSERT_EQ(back.s_in.size(), 4001u);
  for (std::size_t i = 0; i < g.s_in.size(); i += 97) EXPECT_NEAR(back.columns[0][i], g.columns[0][i], 5.1e-6);
  // no temporary left behind
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 3);
  EXPECT_THROW(write_track_csv(g, (dir / "no" / "such" / "x.csv").string(), ""), IoError);
  std::filesystem::remove_all(dir);
}

TEST(TrackRandom, JointsDipEveryRailLength) {
  RandomTrackSpec sp;
  sp.track_class = 6;
  sp.length_ft = 390.0;
  sp.joints = true;
  sp.joint_depth_in = 0.3;
  sp.joint_layout = Joints::square;
  RandomTrackSpec smooth = sp;
  smooth.joints = false;
  const TrackGeometry j = random_track(sp), s = random_track(smooth);
  // square joints: the surface dips by the depth at each joint, the crosslevel does not change
  for (std::size_t i = 0; i < j.s_in.size(); i += 78) {  // every 39 ft
    EXPECT_NEAR(j.columns[0][i] - s.columns[0][i], -0.3, 1e-12);
    EXPECT_NEAR(j.columns[1][i] - s.columns[1][i], 0.0, 1e-12);
  }
  sp.joint_layout = Joints::staggered;
  const TrackGeometry st = random_track(sp);
  // staggered: at a left joint the left rail is 0.3 down and the right rail at mid-rail
  EXPECT_NEAR(st.columns[1][78] - s.columns[1][78], -0.3, 1e-12);
  EXPECT_NEAR(st.columns[1][39] - s.columns[1][39], 0.3, 1e-12);
}

TEST(TrackRandom, BadSpecsAreRefused) {
  RandomTrackSpec sp;
  sp.spacing_ft = 1.0;
  EXPECT_EQ(error_of([&] { random_track(sp); }),
            "frate track random: variable --min-wavelength-ft: the shortest wavelength 1.5 ft needs a "
            "spacing below 0.75 ft (two samples per wavelength), not 1 ft");
  sp = RandomTrackSpec{};
  sp.length_ft = 1.0;
  EXPECT_EQ(error_of([&] { random_track(sp); }),
            "frate track random: variable --length-ft: the length must be at least 4 samples (2 ft), not 1");
  sp = RandomTrackSpec{};
  sp.max_wavelength_ft = 1.0;
  EXPECT_EQ(error_of([&] { random_track(sp); }),
            "frate track random: variable --min-wavelength-ft: the band 1.5..1 ft is empty: need 0 < min < max");
}

}  // namespace
}  // namespace frate
