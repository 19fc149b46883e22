#pragma once
// The rail inputs of Section 6 as RailInput sources, one class each, chosen when the
// model is built (make_rail_input, src/rail/factory.cpp). Each is a pure function of t.
//
//   TH  = 2π(FQ·t + FQDOT·t²/2)                           linear sweep (§6.2)
//   TH  = 2π·FQ·(2^(b·t) - 1)/(b·ln 2), b = BETA/60       log sweep, BETA octaves/min
//   OM  = dTH/dt
//   FIN = DIN, else VIN/OM, else g·GIN/OM²                 (first non-zero wins)
//   SINEIN: ZI = AMP·FIN·sin(TH + PH)·SHAPE                (§6.2)
//   RECSIN: ZI = AMP·FIN·SHAPE·(|sin(TH + PH)| - 0.5)      (§6.3; SINEIN takes precedence)
//   PULSE:  ZI = AMP·DIN·(1 - cos(2π·τ·SPEED/PL)), 0 <= τ <= PL/SPEED, per truck,
//           the second truck τ lagging by (L/12)/SPEED s; BFRONT: truck B first (§6.4)
//   HUNT:   F = FCRB·SHAPE·sin(TH + PHASB) on truck B, FCRA.. PHASA on truck A (§6.5)
//   SHAPE = S1; else (1 - cos(TH/S2))/2, 0 once TH/S2 > 2π; else 1 - exp(-3·FQ·t/S3);
//           else 0 (§6.6)
//   everything periodic is 0 once TH > 2π·NDECAY.
// ZId is the analytic time derivative of ZI.

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "frate/rail_input.hpp"

namespace frate::rail {

/// The phase and envelope the periodic inputs and HUNT share (§6.2, §6.6).
struct Phase {
  double fq = 0.0;       // FQ, Hz
  double fqdot = 0.0;    // FQDOT, Hz/s
  double beta_b = 0.0;   // BETA/60, octaves per second
  double th_end = 0.0;   // 2π·NDECAY, rad
  double s1 = 0.0, s2 = 0.0, s3 = 0.0;  // S1, S2, S3

  /// Phase TH, OM = dTH/dt and dOM/dt at t.
  void at(double t, double& th, double& om, double& omd) const {
    constexpr double two_pi = 6.283185307179586;
    if (beta_b != 0.0) {
      const double ln2b = std::log(2.0) * beta_b;
      const double e = std::exp(ln2b * t);
      th = two_pi * fq * (e - 1.0) / ln2b;
      om = two_pi * fq * e;
      omd = om * ln2b;
    } else {
      th = two_pi * (fq * t + 0.5 * fqdot * t * t);
      om = two_pi * (fq + fqdot * t);
      omd = two_pi * fqdot;
    }
  }

  /// SHAPE and its rate.
  void shape(double t, double th, double om, double& s, double& sd) const {
    if (s1 != 0.0) {
      s = s1;
      sd = 0.0;
    } else if (s2 != 0.0) {
      const double u = th / s2;
      if (u > 6.283185307179586 || u < 0.0) {
        s = 0.0;
        sd = 0.0;
      } else {
        s = 0.5 * (1.0 - std::cos(u));
        sd = 0.5 * std::sin(u) * om / s2;
      }
    } else if (s3 != 0.0) {
      const double a = 3.0 * fq / s3;
      const double e = std::exp(-a * t);
      s = 1.0 - e;
      sd = a * e;
    } else {
      s = 0.0;
      sd = 0.0;
    }
  }
};

/// SINEIN (§6.2) or RECSIN (§6.3) on the six rail inputs.
class PeriodicInput final : public RailInput {
 public:
  enum class Wave { sine, rectified_sine };
  enum class Amplitude { displacement, velocity, acceleration, none };  // FIN from DIN, VIN, GIN

  struct Params {
    Wave wave = Wave::sine;
    Phase phase;
    std::array<double, 6> amp{};     // AMP(1..6)
    std::array<double, 6> ph_rad{};  // PHAS(1..6), rad
    Amplitude fin_kind = Amplitude::none;
    double din = 0.0, vin = 0.0, gin_accel = 0.0;  // DIN in, VIN in/s, g·GIN in/s²
  };
  explicit PeriodicInput(const Params& p);
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  Params p_;
  std::array<double, 6> sin_ph_{}, cos_ph_{};
};

/// PULSE (§6.4): one 1 - cos bump per truck, the second truck later by the car's length.
class PulseInput final : public RailInput {
 public:
  struct Params {
    std::array<double, 6> amp{};  // AMP(1..6)
    double din = 0.0;             // DIN, in
    double duration = 0.0;        // PL/SPEED, s
    double omega = 0.0;           // 2π·SPEED/PL, rad/s
    double t0_b = 0.0, t0_a = 0.0;  // start of the pulse at each truck, s
  };
  explicit PulseInput(const Params& p) : p_(p) {}
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  Params p_;
};

/// HUNT (§6.5): sinusoidal lateral creep forces on the two trucks.
class HuntInput final : public RailInput {
 public:
  struct Params {
    Phase phase;
    double fcrb = 0.0, fcra = 0.0;        // FCRB, FCRA, lb
    double phasb = 0.0, phasa = 0.0;      // PHASB, PHASA, rad
  };
  explicit HuntInput(const Params& p);
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  Params p_;
  double sin_phb_ = 0.0, cos_phb_ = 1.0, sin_pha_ = 0.0, cos_pha_ = 1.0;
};

/// No rail input: the car on perfect track.
class NoInput final : public RailInput {
 public:
  void evaluate(double, RailSample& out) const override { out = RailSample{}; }
  std::string describe() const override { return "none"; }
};

/// The sum of several sources (PULSE with HUNT, or a track file with joints on top).
/// A part's zero contributions are skipped, so that a sum with one live part gives
/// that part's sample bit for bit (signed zeros included).
class SumOfInputs final : public RailInput {
 public:
  explicit SumOfInputs(std::vector<std::shared_ptr<const RailInput>> parts) : parts_(std::move(parts)) {}
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  std::vector<std::shared_ptr<const RailInput>> parts_;
};

}  // namespace frate::rail
