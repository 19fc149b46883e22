// A distance window on a speed ramp (EXCIT TRACK with TSPEED and TACCEL): each window is
// the distance travelled from its start at the speed of that moment, not at the speed of
// t = 0 (docs/criteria.md, "Windows and statistics").

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "frate/compat.hpp"
#include "frate/criteria.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run_criteria.hpp"

using namespace frate;
using namespace frate::criteria;

TEST(CriteriaRampWindow, DistanceWindowFollowsTaccel) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("frate_ramp_window_{}", ::getpid());
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "level.csv");  // level, straight track, 400 ft
    f << "distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";
    for (int i = 0; i <= 400; ++i) f << i << ",0,0,0,0\n";
  }
  Input in = read_input(std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml");
  in.source = (dir / "deck.nml").string();  // TRACK is relative to the deck's folder
  in.excit.track = "level.csv";
  in.excit.tspeed = 20.0;  // mph: 29.333 ft/s
  in.excit.taccel = 5.0;   // mph/s: 7.3333 ft/s²
  in.contrl.startm = 1.0;
  in.contrl.stoptm = 3.0;
  in.contrl.debug = false;
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  const double v0 = 20.0 * 22.0 / 15.0, a = 5.0 * 22.0 / 15.0;
  ASSERT_NEAR(implied_speed_ft_per_s(m), v0, 1e-12);
  ASSERT_NEAR(implied_accel_ft_per_s2(m), a, 1e-12);

  const CriteriaSet set = parse_criteria(
      "[[criterion]]\nid = \"roll\"\nquantity = \"carbody_roll\"\nwindow = { distance_ft = 50 }\n"
      "stat = \"p2p\"\npass_if = \"<=\"\nlimit = 6\n",
      "ramp.toml");
  const CriteriaReport r = evaluate_run(set, m, implied_speed_ft_per_s(m));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(r.results.size(), 1u);
  const CriterionResult& c = r.results[0];
  ASSERT_TRUE(c.available) << c.why;
  EXPECT_NEAR(r.accel_ft_per_s2, a, 1e-12);
  ASSERT_GE(c.t_s, 1.0 - 1e-9);
  // the window from t_s: V·τ + a·τ²/2 = 50 ft with V = V0 + a·t_s, the root (-V + √(V² + 2a·50)) / a
  const double v = v0 + a * c.t_s;
  const double tau = (-v + std::sqrt(v * v + 2.0 * a * 50.0)) / a;
  EXPECT_EQ(c.window_samples, static_cast<std::size_t>(std::llround(tau / 0.005)) + 1);
  // at t = 1 s that is 1.216 s (244 samples), where the speed of t = 0 would give 50 / V0 = 1.705 s
  EXPECT_LT(c.window_samples, (WindowSpec{0.0, 50.0}).samples(0.005, v0) - 90);
  // the distance of the worst window's start is the ramp's, V0·t + a·t²/2
  EXPECT_NEAR(c.distance_ft, v0 * c.t_s + 0.5 * a * c.t_s * c.t_s, 1e-9);
  // and the listing says it follows the ramp
  EXPECT_NE(criteria_table(r).find("+7.333 FT/S2 (+5 MPH/S): DISTANCE WINDOWS AT EACH MOMENT'S SPEED"), std::string::npos)
      << criteria_table(r);
}
