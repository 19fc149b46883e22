// Static equilibrium (Section 4.3, Fig. 4.6 "THE INITIAL DEFLECTIONS ARE").
// Documented mode: Newton on the generalized forces with velocities zero, no
// excitation and the friction sliders unloaded. compat 1981: the closed form that
// reproduces the printed deflections (reconstruction FRATX1.md §3).

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/run.hpp"
#include "model/assembly.hpp"
#include "model/model_core.hpp"

namespace frate {

namespace {

/// Carbody dead weight on each truck, lading included: the same split as build_model's MCPL.
std::array<double, 2> centre_plate_loads(const Model& m) {
  const ModelCore& c = *m.core;
  double b = 0.5 * c.m3 * c.g, total = c.m3 * c.g;
  for (int i = 0; i < c.n_lading; ++i) {
    const double w = c.lading[i].m * c.g;
    b += w * (0.5 + c.lading[i].dlad / (2.0 * c.half_l));
    total += w;
  }
  return {b, total - b};
}

/// The closed form: F4s per truck, wheels sharing (F4s + M·g), carbody points
/// Z_truck - F4s/K4 - COEF(7|8)·η0, Z3 their mean, θ from their difference,
/// ZL = Z3 + DLAD·θ + RLAD·φ3 - MLAD·g/KLAD(z) + COEF(8+i)·η0.
/// FRATF1's closed form, bottom-up (FRATF1.md §4): trailer loads, centre plate loads,
/// modal η_m = Q_m/ω², truck and flatcar deflections (linear), tandems, then the trailer
/// pitch θV = atan(D/(VL3+VL4)) (trig) and its c.g. on the chord less (VH/2)(1 - cosθV).
State closed_form_fratf1(const Model& m) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  State s;
  s.y.assign(m.n_state(), 0.0);
  auto set = [&](int k, double v) { s.y[2 * k + 1] = v; };
  const detail::Fratf1Loads ld = detail::fratf1_static_loads(c);
  const double f4 = ld.centre_plate[0], f10 = ld.centre_plate[1];
  double eta[4] = {0, 0, 0, 0};
  for (int md = 0; md < c.n_modes; ++md) {
    const auto& co = c.coef[md];
    double q = co[1] * f4 + co[6] * f10;
    for (int j = 0; j < c.n_trailers; ++j) {
      const TrailerCore& t = c.trailer[j];
      q -= co[t.loc_hitch_z] * ld.hitch[j] + (co[t.loc_tyre_left] + co[t.loc_tyre_right]) * ld.tyre[j];
    }
    eta[md] = c.omega2_m[md] > 0.0 ? q / c.omega2_m[md] : 0.0;
    set(d.eta + md, eta[md]);
  }
  auto modal = [&](int loc) {
    double v = 0.0;
    for (int md = 0; md < c.n_modes; ++md) v += c.coef[md][loc] * eta[md];
    return v;
  };
  const int tz[2] = {d.z_b, d.z_a}, loc_cp[2] = {1, 6};
  double zcp[2];
  for (int b = 0; b < 2; ++b) {
    const auto& p = c.truck[b];
    const double load = ld.centre_plate[b];
    const double z = -(load + p.mass * c.g) / (p.wheel_left.k + p.wheel_right.k);
    set(tz[b], z);
    zcp[b] = z - load / p.vertical.k - modal(loc_cp[b]);
    s.slip[b].disr4 = load / p.vertical.k;
  }
  const double z3 = 0.5 * (zcp[0] + zcp[1]);
  const double th = (zcp[0] - zcp[1]) / (2.0 * c.half_l);
  set(d.z_c, z3);
  set(d.theta, th);
  for (int j = 0; j < c.n_trailers; ++j) {
    const TrailerCore& t = c.trailer[j];
    const double tyre_pt = z3 + t.vl2 * th + 0.5 * (modal(t.loc_tyre_left) + modal(t.loc_tyre_right));
    const double z4 = tyre_pt - ld.tyre[j] / t.tyre_left.k;
    const double zh = z3 + t.vl1 * th + modal(t.loc_hitch_z) - ld.hitch[j] / t.hitch_z.k;
    const double zt = z4 - 0.5 * ld.tandem[j] / t.susp_left.k;
    const double span = t.vl3 + t.vl4;
    const double tv = c.trig ? std::atan((zh - zt) / span) : (zh - zt) / span;
    const double drop = c.trig ? t.vh_half * (1.0 - std::cos(tv)) : 0.0;
    const double z5 = (t.vl3 * zh + t.vl4 * zt) / span - drop;
    set(d.z_tandem[j], z4);
    set(d.z_body[j], z5);
    set(d.pitch_body[j], tv);
    for (int i = t.lading_first; i < t.lading_first + t.lading_count; ++i) {
      const LadingCore& l = c.lading[i];
      const double dz = c.trig ? l.dlad * std::sin(tv) - l.hl * (1.0 - std::cos(tv)) : l.dlad * tv;
      set(m.lading_z(i), z5 + dz - l.m * c.g / l.z.k);
    }
  }
  return s;
}

State closed_form(const Model& m) {
  const ModelCore& c = *m.core;
  if (c.fratf1) return closed_form_fratf1(m);
  const DofIndex& d = m.dof;
  State s;
  s.y.assign(m.n_state(), 0.0);
  auto set = [&](int k, double v) { s.y[2 * k + 1] = v; };
  const auto f4s = centre_plate_loads(m);
  double eta0 = 0.0;
  if (c.has_mode && c.omega2 > 0.0) {
    double q = c.c_z[0] * f4s[0] + c.c_z[1] * f4s[1];
    if (!m.compat.static_eta_excludes_lading)
      for (int i = 0; i < c.n_lading; ++i) q += c.lading_q_sign * c.lading[i].c_z * c.lading[i].m * c.g;
    eta0 = q / c.omega2;
  }
  double zcp[2];
  const int tz[2] = {d.z_b, d.z_a};
  for (int b = 0; b < 2; ++b) {
    const auto& p = c.truck[b];
    const double kw = p.wheel_left.k + p.wheel_right.k;
    if (!(kw > 0.0) || !(p.vertical.k > 0.0))
      throw ModelError("statics: the wheel and vertical suspension springs must be positive");
    const double z = -(f4s[b] + p.mass * c.g) / kw;
    set(tz[b], z);
    zcp[b] = z - f4s[b] / p.vertical.k - c.c_z[b] * eta0;
    s.slip[b].disr4 = f4s[b] / p.vertical.k;
  }
  const double z3 = 0.5 * (zcp[0] + zcp[1]);
  const double th = (zcp[0] - zcp[1]) / (2.0 * c.half_l);
  set(d.z_c, z3);
  set(d.theta, th);
  set(d.eta, eta0);
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    set(m.lading_z(i), z3 + l.dlad * th - l.m * c.g / l.z.k + l.c_z * eta0);
  }
  return s;
}

/// Generalized-force residual (mass·acceleration per DOF) at displacements u, velocities 0.
void residual(const Model& m, const std::vector<double>& u, Workspace& ws, std::vector<double>& y,
              std::vector<double>& dydt, Eigen::VectorXd& r) {
  const int n = m.n_dof;
  for (int k = 0; k < n; ++k) {
    y[2 * k] = 0.0;
    y[2 * k + 1] = u[k];
  }
  const std::array<SlipMemory, 2> slip{};
  derivatives(m, slip, 0.0, y.data(), dydt.data(), ws);
  for (int k = 0; k < n; ++k) r[k] = m.mass[k] * dydt[2 * k];
}

}  // namespace

double static_residual(const Model& m, const State& s) {
  Workspace ws(m);
  ws.statics = true;
  std::vector<double> y(s.y), dydt(m.n_state());
  for (int k = 0; k < m.n_dof; ++k) y[2 * k] = 0.0;
  derivatives(m, s.slip, 0.0, y.data(), dydt.data(), ws);
  double r = 0.0;
  for (int k = 0; k < m.n_dof; ++k) r = std::max(r, std::abs(m.mass[k] * dydt[2 * k]));
  return r;
}

State static_equilibrium(const Model& m) {
  State s = closed_form(m);
  if (m.compat.closed_form_statics) return s;

  // Newton with a central-difference Jacobian (the statics are piecewise linear)
  const int n = m.n_dof;
  Workspace ws(m);
  ws.statics = true;
  std::vector<double> u(n), y(m.n_state()), dydt(m.n_state());
  for (int k = 0; k < n; ++k) u[k] = s.y[2 * k + 1];
  Eigen::VectorXd r(n), rp(n), rm(n);
  Eigen::MatrixXd jac(n, n);
  double weight = m.core->m3 * m.g;
  for (int i = 0; i < m.core->n_lading; ++i) weight += m.core->lading[i].m * m.g;
  for (int j = 0; j < m.core->n_trailers; ++j)
    weight += (m.core->trailer[j].m_body + m.core->trailer[j].m_tandem) * m.g;
  const double tol = 1e-12 * weight;
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    residual(m, u, ws, y, dydt, r);
    if (r.cwiseAbs().maxCoeff() < tol) {
      converged = true;
      break;
    }
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(u[j]));
      const double u0 = u[j];
      u[j] = u0 + h;
      residual(m, u, ws, y, dydt, rp);
      u[j] = u0 - h;
      residual(m, u, ws, y, dydt, rm);
      u[j] = u0;
      jac.col(j) = (rp - rm) / (2.0 * h);
    }
    const Eigen::VectorXd du = jac.fullPivLu().solve(-r);
    for (int k = 0; k < n; ++k) u[k] += du[k];
  }
  if (!converged) {
    residual(m, u, ws, y, dydt, r);
    if (!(r.cwiseAbs().maxCoeff() < 1e-9 * weight))
      throw NumericalError(0.0, "", fmt::format("static equilibrium did not converge (residual {:.3e} lb)",
                                                r.cwiseAbs().maxCoeff()));
  }
  for (int k = 0; k < n; ++k) s.y[2 * k + 1] = u[k];
  // sliders unloaded at the static state
  residual(m, u, ws, y, dydt, r);
  for (int b = 0; b < 2; ++b) s.slip[b] = ws.slip_next[b];
  return s;
}

std::vector<InitialDeflection> initial_deflections(const Model& m, const State& s) {
  const DofIndex& d = m.dof;
  auto dis = [&](int k) { return s.y[2 * k + 1]; };
  std::vector<InitialDeflection> out = {
      {"Z(1)", dis(d.z_b)}, {"Z(2)", dis(d.z_a)}, {"Z(3)", dis(d.z_c)}, {"THETA", dis(d.theta)}};
  if (m.program == Program::FRATF1) {  // Fig. 5.6: the tandems, trailers and their pitch
    out.push_back({"Z(4)", dis(d.z_tandem[0])});
    out.push_back({"Z(5)", dis(d.z_body[0])});
    out.push_back({"THETA V", dis(d.pitch_body[0])});
    out.push_back({"Z(6)", dis(d.z_tandem[1])});
    out.push_back({"Z(7)", dis(d.z_body[1])});
    out.push_back({"THETA T", dis(d.pitch_body[1])});
  }
  for (int i = 0; i < m.n_lading; ++i) out.push_back({fmt::format("ZLAD({})", i + 1), dis(m.lading_z(i))});
  return out;
}

}  // namespace frate
