#pragma once
// The forcing functions of Section 6: rail inputs ZI(1..6) and their rates, and the
// hunting creep forces on the two trucks. A pure function of time.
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
//   everything is 0 once TH > 2π·NDECAY.
// ZId is the analytic time derivative of ZI.

#include <array>
#include <cmath>

namespace frate {

struct Excitation {
  enum class Kind { none, sine, rectified_sine, pulse };
  Kind kind = Kind::none;
  std::array<double, 6> amp{};     // AMP(1..6)
  std::array<double, 6> sin_ph{};  // sin(PH(i))
  std::array<double, 6> cos_ph{};  // cos(PH(i))
  double fq = 0.0;       // FQ, Hz
  double fqdot = 0.0;    // FQDOT, Hz/s
  double beta_b = 0.0;   // BETA/60, octaves per second
  double th_end = 0.0;   // 2π·NDECAY, rad
  int fin_kind = 0;      // 0 DIN, 1 VIN, 2 GIN, 3 none
  double din = 0.0, vin = 0.0, gin_accel = 0.0;  // in, in/s, g·GIN in/s²
  double s1 = 0.0, s2 = 0.0, s3 = 0.0;
  // pulse
  double pulse_duration = 0.0;  // PL/SPEED, s
  double pulse_omega = 0.0;     // 2π·SPEED/PL, rad/s
  double t0_b = 0.0, t0_a = 0.0;  // start of the pulse at each truck, s
  // hunt
  bool hunt = false;
  double fcrb = 0.0, fcra = 0.0;
  double sin_phb = 0.0, cos_phb = 1.0, sin_pha = 0.0, cos_pha = 1.0;

  /// Phase TH, OM = dTH/dt and dOM/dt at t.
  void phase(double t, double& th, double& om, double& omd) const {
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

  void evaluate(double t, double* zi, double* zid, double* hunt_force) const {
    for (int i = 0; i < 6; ++i) zi[i] = zid[i] = 0.0;
    hunt_force[0] = hunt_force[1] = 0.0;
    if (kind == Kind::pulse) {
      for (int b = 0; b < 2; ++b) {
        const double tau = t - (b == 0 ? t0_b : t0_a);
        if (tau < 0.0 || tau > pulse_duration) continue;
        const double c = std::cos(pulse_omega * tau), s = std::sin(pulse_omega * tau);
        for (int j = 0; j < 3; ++j) {
          const int i = 3 * b + j;
          zi[i] = amp[i] * din * (1.0 - c);
          zid[i] = amp[i] * din * pulse_omega * s;
        }
      }
    }
    const bool periodic = kind == Kind::sine || kind == Kind::rectified_sine;
    if (!periodic && !hunt) return;
    double th, om, omd;
    phase(t, th, om, omd);
    if (th > th_end) return;
    double sh, shd;
    shape(t, th, om, sh, shd);
    const double sth = std::sin(th), cth = std::cos(th);
    if (periodic) {
      double fin = 0.0, find = 0.0;
      switch (fin_kind) {
        case 0: fin = din; break;
        case 1:
          if (om != 0.0) { fin = vin / om; find = -vin * omd / (om * om); }
          break;
        case 2:
          if (om != 0.0) { fin = gin_accel / (om * om); find = -2.0 * gin_accel * omd / (om * om * om); }
          break;
        default: break;
      }
      for (int i = 0; i < 6; ++i) {
        if (amp[i] == 0.0) continue;
        const double sp = sth * cos_ph[i] + cth * sin_ph[i];  // sin(TH + PH)
        const double cp = cth * cos_ph[i] - sth * sin_ph[i];  // cos(TH + PH)
        double w, wd;
        if (kind == Kind::sine) {
          w = sp;
          wd = cp * om;
        } else {
          w = std::abs(sp) - 0.5;
          wd = (sp < 0.0 ? -cp : cp) * om;
        }
        zi[i] = amp[i] * fin * w * sh;
        zid[i] = amp[i] * (find * w * sh + fin * wd * sh + fin * w * shd);
      }
    }
    if (hunt) {
      hunt_force[0] = fcrb * sh * (sth * cos_phb + cth * sin_phb);
      hunt_force[1] = fcra * sh * (sth * cos_pha + cth * sin_pha);
    }
  }
};

}  // namespace frate
