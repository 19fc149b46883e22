// The generic numerics of issue 14 against closed forms: Jacobian, eigen analysis,
// frequency response, dopri5 with dense output and events, RK4's order.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "frate/dense_integrator.hpp"
#include "frate/errors.hpp"
#include "frate/linear.hpp"

namespace fl = frate::linear;
using std::numbers::pi;

namespace {

// m·ẍ + c·ẋ + k·x = k·u + c·u̇ (a mass on a spring and damper over a moving base),
// state y = (ẋ, x): frate's layout
constexpr double m_ = 2.0, k_ = 800.0, c_ = 8.0;

void oscillator(const double* x, double* out) {  // x = (ẋ, x, u, u̇)
  out[0] = (-c_ * x[0] - k_ * x[1] + k_ * x[2] + c_ * x[3]) / m_;
  out[1] = x[0];
}

fl::DofLayout one_dof() { return fl::DofLayout::interleaved({"Z3"}, {m_}); }

}  // namespace

TEST(LinearJacobian, OscillatorIsExact) {
  const Eigen::MatrixXd j = fl::jacobian(oscillator, {0.3, -0.1, 0.0, 0.0}, 2);
  EXPECT_NEAR(j(0, 0), -c_ / m_, 1e-7);
  EXPECT_NEAR(j(0, 1), -k_ / m_, 1e-6);
  EXPECT_NEAR(j(0, 2), k_ / m_, 1e-6);
  EXPECT_NEAR(j(0, 3), c_ / m_, 1e-7);
  EXPECT_NEAR(j(1, 0), 1.0, 1e-9);
  EXPECT_NEAR(j(1, 1), 0.0, 1e-9);
}

TEST(LinearJacobian, RichardsonIsFourthOrderOnASmoothFunction) {
  auto f = [](const double* x, double* o) {
    o[0] = std::sin(x[0]) * x[1];
    o[1] = std::exp(x[1]);
  };
  fl::JacobianOptions opt;
  opt.rel_step = 1e-3;  // large, so that the truncation error shows
  const Eigen::MatrixXd j = fl::jacobian(f, {0.7, 1.3}, 2, {}, opt);
  EXPECT_NEAR(j(0, 0), std::cos(0.7) * 1.3, 1e-11);
  EXPECT_NEAR(j(0, 1), std::sin(0.7), 1e-11);
  EXPECT_NEAR(j(1, 1), std::exp(1.3), 1e-10);
  opt.richardson = false;  // the plain central difference is off by ~h²/6·f'''
  const Eigen::MatrixXd j2 = fl::jacobian(f, {0.7, 1.3}, 2, {}, opt);
  EXPECT_GT(std::abs(j2(1, 1) - std::exp(1.3)), 1e-8);
}

TEST(LinearModes, OscillatorFrequencyAndDamping) {
  const Eigen::MatrixXd j = fl::jacobian(oscillator, {0.0, 0.0, 0.0, 0.0}, 2);
  const auto modes = fl::modal_analysis(j.leftCols(2), one_dof());
  ASSERT_EQ(modes.size(), 1u);
  const double wn = std::sqrt(k_ / m_);
  EXPECT_NEAR(modes[0].frequency_hz, wn / (2 * pi), 1e-8);
  EXPECT_NEAR(modes[0].damping_ratio, c_ / (2.0 * std::sqrt(k_ * m_)), 1e-9);
  EXPECT_NEAR(modes[0].damped_frequency_hz, wn * std::sqrt(1 - 0.01) / (2 * pi), 1e-8);
  EXPECT_TRUE(modes[0].oscillatory);
  EXPECT_EQ(modes[0].name, "carbody bounce");
  EXPECT_EQ(modes[0].shape[0], std::complex<double>(1.0, 0.0));
  // V = f·Lr: 39 ft at f Hz, in mph (15/22 mph per ft/s)
  EXPECT_NEAR(modes[0].speed_mph_lr, wn / (2 * pi) * 39.0 * 15.0 / 22.0, 1e-9);
  EXPECT_NEAR(modes[0].speed_mph_half, 0.5 * modes[0].speed_mph_lr, 1e-12);
}

TEST(LinearModes, OverdampedRootsAreReal) {
  Eigen::MatrixXd a(2, 2);  // ζ = 2: λ = ωn(−2 ± √3)
  a << -4.0, -1.0, 1.0, 0.0;
  const auto modes = fl::modal_analysis(a, fl::DofLayout::interleaved({"Z3"}, {1.0}));
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_FALSE(modes[0].oscillatory);
  EXPECT_NEAR(modes[0].lambda.real() * modes[1].lambda.real(), 1.0, 1e-12);
  EXPECT_NEAR(modes[0].damping_ratio, 1.0, 1e-12);
}

TEST(LinearModes, NamesFromTheShape) {
  const fl::DofLayout l = fl::DofLayout::interleaved({"X3", "PHI3", "Z1", "Z2"}, {300.0, 5e5, 22.0, 22.0});
  fl::Mode md;
  auto set = [&](std::vector<std::complex<double>> s) {
    md.shape = s;
    md.energy_share.clear();
    double tot = 0.0;
    for (std::size_t k = 0; k < s.size(); ++k) tot += l.mass[k] * std::norm(s[k]);
    for (std::size_t k = 0; k < s.size(); ++k) md.energy_share.push_back(l.mass[k] * std::norm(s[k]) / tot);
  };
  set({-60.0, 1.0, 0.0, 0.0});  // X3 = z_rc·PHI3 with the roll centre 60 in below the c.g.
  EXPECT_EQ(fl::name_mode(md, l), "lower sway");
  set({60.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(fl::name_mode(md, l), "upper sway");
  set({0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(fl::name_mode(md, l), "carbody roll");
  set({0.0, 0.0, 1.0, -1.0});
  EXPECT_EQ(fl::name_mode(md, l), "trucks bounce in anti-phase");
  set({0.0, 0.0, 1.0, 0.01});
  EXPECT_EQ(fl::name_mode(md, l), "truck B bounce");
}

TEST(LinearFresp, OscillatorMatchesTheClosedForm) {
  const Eigen::MatrixXd j = fl::jacobian(oscillator, {0.0, 0.0, 0.0, 0.0}, 2);
  const Eigen::MatrixXd a = j.leftCols(2);
  const Eigen::VectorXd b = j.col(2), bd = j.col(3);
  // output: the spring force k(u - x) + c(u̇ - ẋ)
  Eigen::MatrixXd c(1, 2);
  c << -c_, -k_;
  Eigen::VectorXd d(1), dd(1);
  d << k_;
  dd << c_;
  const auto hz = fl::log_frequencies(0.1, 20.0, 41);
  EXPECT_DOUBLE_EQ(hz.front(), 0.1);
  EXPECT_DOUBLE_EQ(hz.back(), 20.0);
  const auto fr = fl::frequency_response(a, b, bd, c, d, dd, hz);
  for (std::size_t i = 0; i < hz.size(); ++i) {
    const double w = 2 * pi * hz[i];
    const std::complex<double> jw(0.0, w);
    const std::complex<double> h = (k_ + jw * c_) / (k_ - m_ * w * w + jw * c_);
    const std::complex<double> x = fr.state[i][1];
    EXPECT_NEAR(std::abs(x), std::abs(h), 1e-7 * std::abs(h)) << hz[i];
    EXPECT_NEAR(std::arg(x), std::arg(h), 1e-7) << hz[i];
    EXPECT_NEAR(std::abs(fr.state[i][0] - jw * h), 0.0, 1e-6 * std::abs(jw * h));  // velocity = jω·x
    const std::complex<double> f = (k_ + jw * c_) * (1.0 - h);
    EXPECT_NEAR(std::abs(fr.output[i][0] - f), 0.0, 1e-6 * std::abs(f) + 1e-9);
  }
}

TEST(LinearFresp, BadRangeIsAnError) {
  EXPECT_THROW(fl::log_frequencies(0.0, 20.0, 10), frate::Error);
  EXPECT_THROW(fl::log_frequencies(2.0, 1.0, 10), frate::Error);
  EXPECT_THROW(fl::log_frequencies(0.1, 1.0, 1), frate::Error);
}

namespace {
// ẍ = -ω²x, x(0) = 1: x = cos ωt
constexpr double w0 = 2.0 * pi;
void harmonic(double, const double* y, double* d) {
  d[0] = -w0 * w0 * y[1];
  d[1] = y[0];
}
}  // namespace

TEST(LinearDense, MeetsItsToleranceOnTheSchedule) {
  for (double tol : {1e-6, 1e-9}) {
    std::vector<double> y = {0.0, 1.0};
    std::vector<double> times;
    for (int i = 0; i <= 100; ++i) times.push_back(0.05 * i);
    double worst = 0.0;
    int calls = 0;
    std::vector<double> seen;
    fl::DenseOptions opt;
    opt.abs_tol = opt.rel_tol = tol;
    const auto rep = fl::integrate_dense(harmonic, 0.0, 5.0, y, times, [&](double t, const double* s) {
      ++calls;
      seen.push_back(t);
      worst = std::max(worst, std::abs(s[1] - std::cos(w0 * t)));
    }, {}, {}, opt);
    EXPECT_EQ(calls, 101);
    EXPECT_EQ(seen, times);  // the observer sees exactly the schedule
    // five periods: the global error stays within a few hundred local tolerances
    EXPECT_LT(worst, 300.0 * tol) << tol;
    EXPECT_GT(rep.steps, 10);
    EXPECT_NEAR(y[1], std::cos(w0 * 5.0), 300.0 * tol);
  }
}

TEST(LinearDense, LocatesCrossingsTo1e7) {
  // x = cos 2πt: falls through 0 at 0.25, 1.25, ..., rises at 0.75, 1.75, ...
  // g = max(0, x), a force that goes to zero and stays there: only falling crossings
  std::vector<double> y = {0.0, 1.0};
  std::vector<fl::EventFunction> ev = {
      {"x", [](double, const double* s) { return s[1]; }, fl::EventFunction::Direction::either},
      {"force", [](double, const double* s) { return std::max(0.0, s[1]); }, fl::EventFunction::Direction::falling}};
  fl::DenseOptions opt;
  opt.abs_tol = opt.rel_tol = 1e-10;
  const auto rep = fl::integrate_dense(harmonic, 0.0, 2.0, y, {}, {}, ev, {}, opt);
  std::vector<double> x_t, f_t;
  for (const auto& e : rep.events) (e.event == 0 ? x_t : f_t).push_back(e.t);
  ASSERT_EQ(x_t.size(), 4u);
  ASSERT_EQ(f_t.size(), 2u);
  const double expect[4] = {0.25, 0.75, 1.25, 1.75};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x_t[i], expect[i], 1e-7);
  EXPECT_NEAR(f_t[0], 0.25, 1e-7);
  EXPECT_NEAR(f_t[1], 1.25, 1e-7);
  EXPECT_TRUE(rep.events[0].falling);
  EXPECT_FALSE(rep.events[2].falling);  // the rise at 0.75 (force's 0.25 is events[1])
}

TEST(LinearDense, HookRestartsTheStepper) {
  std::vector<double> y = {0.0, 1.0};
  int hooks = 0;
  const auto rep = fl::integrate_dense(harmonic, 0.0, 1.0, y, {}, {}, {}, [&](double, const double*) {
    ++hooks;
    return hooks % 2 == 0;
  });
  EXPECT_EQ(rep.restarts, hooks / 2);
  EXPECT_NEAR(y[1], 1.0, 1e-6);  // a restart loses nothing
}

TEST(LinearDense, NonFiniteStateIsANumericalError) {
  std::vector<double> y = {1.0};
  auto blow = [](double, const double* s, double* d) { d[0] = s[0] * s[0]; };  // y = 1/(1 - t)
  fl::DenseOptions opt;
  opt.max_steps = 200000;  // either the overflow or the step guard: both are NumericalError
  EXPECT_THROW(fl::integrate_dense(blow, 0.0, 2.0, y, {}, {}, {}, {}, opt), frate::NumericalError);
}

TEST(LinearRk4, ObservedOrderIsFour) {
  double err[2];
  for (int i = 0; i < 2; ++i) {
    std::vector<double> y = {0.0, 1.0};
    err[i] = 0.0;  // the largest error over the run (at a whole period it nearly cancels)
    fl::integrate_rk4(harmonic, 0.0, 1.0, 50L << i, y, [&](double t, const double* s) {
      err[i] = std::max(err[i], std::abs(s[1] - std::cos(w0 * t)));
    });
  }
  EXPECT_NEAR(std::log2(err[0] / err[1]), 4.0, 0.1);
}
