// Static equilibrium (Section 4.3, Fig. 4.6 "THE INITIAL DEFLECTIONS ARE").
// Documented mode: Newton on the generalized forces with velocities zero, no rail
// input and the friction sliders unloaded, from the vehicle's closed form. compat 1981:
// the closed form alone, which reproduces the printed deflections. static_equilibrium_at: the
// same Newton, damped, on the track as it is at a time t (curving loads, a spiral's twist).

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"

namespace frate {

namespace {

// Newton's settings: the statics are piecewise linear, so a handful of iterations land
// on the branch and converge to round-off
constexpr int newton_max_iterations = 30;
constexpr double newton_tolerance = 1e-12;      // residual, fraction of the static weight
constexpr double newton_accept = 1e-9;          // residual accepted after the last iteration
constexpr double jacobian_relative_step = 1e-6; // central differences, of max(1, |u|) in or rad

/// Generalized-force residual (mass·acceleration per DOF) at displacements u, velocities 0.
void residual(const Model& m, double t, const std::vector<double>& u, const Memory& unloaded, Workspace& ws,
              std::vector<double>& y, std::vector<double>& dydt, Eigen::VectorXd& r) {
  const int n = m.n_dof;
  for (int k = 0; k < n; ++k) {
    y[2 * k] = 0.0;
    y[2 * k + 1] = u[k];
  }
  derivatives(m, unloaded, t, y.data(), dydt.data(), ws);
  for (int k = 0; k < n; ++k) r[k] = m.mass[k] * dydt[2 * k];
}

}  // namespace

double static_residual(const Model& m, const State& s) {
  Workspace ws(m);
  ws.statics = true;
  std::vector<double> y(s.y), dydt(m.n_state());
  for (int k = 0; k < m.n_dof; ++k) y[2 * k] = 0.0;
  derivatives(m, s.memory, 0.0, y.data(), dydt.data(), ws);
  double r = 0.0;
  for (int k = 0; k < m.n_dof; ++k) r = std::max(r, std::abs(m.mass[k] * dydt[2 * k]));
  return r;
}

StaticFrame static_frame(const Model& m, const State& s, bool with_rail) {
  Workspace ws(m);
  ws.statics = true;
  ws.statics_rail = with_rail;
  StaticFrame f;
  f.y = s.y;
  for (int k = 0; k < m.n_dof; ++k) f.y[2 * k] = 0.0;
  f.ydot.assign(f.y.size(), 0.0);
  derivatives(m, s.memory, with_rail ? s.t : 0.0, f.y.data(), f.ydot.data(), ws);
  f.force = ws.force;
  f.rail = ws.rail;
  return f;
}

namespace {

// the damped Newton of static_equilibrium_at: backtracking on a merit |r|² whose moment rows are
// taken at a lever of 100 in, halving the step up to 30 times; more iterations for the kinks
constexpr int damped_max_iterations = 200;
constexpr int damped_max_halvings = 30;
constexpr double damped_moment_lever_in = 100.0;

State solve_statics(const Model& m, double t, bool with_rail, bool damped = false) {
  State s = m.vehicle->closed_form_statics(m);
  const Memory unloaded(m.vehicle->memory_layout());  // statics: the sliders' memory is unused
  s.memory.slot.resize(unloaded.slot.size(), 0.0);
  m.vehicle->lag_free(m, s.y.data(), s.memory);  // the lag starts from the static state
  if (m.compat.closed_form_statics) return s;

  const int n = m.n_dof;
  Workspace ws(m);
  ws.statics = true;
  ws.statics_rail = with_rail;
  std::vector<double> u(n), y(m.n_state()), dydt(m.n_state());
  for (int k = 0; k < n; ++k) u[k] = s.y[2 * k + 1];
  Eigen::VectorXd r(n), rp(n), rm(n);
  Eigen::MatrixXd jac(n, n);
  const double weight = m.vehicle->static_weight(m);
  bool converged = false;
  const int max_iterations = damped ? damped_max_iterations : newton_max_iterations;
  auto merit = [&](const Eigen::VectorXd& v) {
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      const double x = m.rotational[static_cast<std::size_t>(k)] ? v[k] / damped_moment_lever_in : v[k];
      sum += x * x;
    }
    return sum;
  };
  std::vector<double> u_try(damped ? n : 0);
  for (int it = 0; it < max_iterations; ++it) {
    residual(m, t, u, unloaded, ws, y, dydt, r);
    if (r.cwiseAbs().maxCoeff() < newton_tolerance * weight) {
      converged = true;
      break;
    }
    for (int j = 0; j < n; ++j) {
      const double h = jacobian_relative_step * std::max(1.0, std::abs(u[j]));
      const double u0 = u[j];
      u[j] = u0 + h;
      residual(m, t, u, unloaded, ws, y, dydt, rp);
      u[j] = u0 - h;
      residual(m, t, u, unloaded, ws, y, dydt, rm);
      u[j] = u0;
      jac.col(j) = (rp - rm) / (2.0 * h);
    }
    const Eigen::VectorXd du = jac.fullPivLu().solve(-r);
    if (!damped) {
      for (int k = 0; k < n; ++k) u[k] += du[k];
      continue;
    }
    const double m0 = merit(r);
    double alpha = 1.0;
    for (int h = 0; h <= damped_max_halvings; ++h, alpha *= 0.5) {
      for (int k = 0; k < n; ++k) u_try[k] = u[k] + alpha * du[k];
      residual(m, t, u_try, unloaded, ws, y, dydt, rp);
      if (merit(rp) < m0) break;
    }
    u.swap(u_try);
  }
  if (!converged) {
    residual(m, t, u, unloaded, ws, y, dydt, r);
    Eigen::Index worst = 0;
    const double rmax = r.cwiseAbs().maxCoeff(&worst);
    if (!(rmax < newton_accept * weight)) {
      const std::string& dof = m.dof_names[static_cast<std::size_t>(worst)];
      throw NumericalError(t, dof,
                           fmt::format("static equilibrium did not converge: the residual of {} is {:.3e} {} "
                                       "after {} Newton iterations",
                                       dof, r[worst], m.rotational[static_cast<std::size_t>(worst)] ? "in.lb" : "lb",
                                       max_iterations));
    }
  }
  for (int k = 0; k < n; ++k) s.y[2 * k + 1] = u[k];
  // sliders unloaded at the static state
  residual(m, t, u, unloaded, ws, y, dydt, r);
  s.memory = ws.next;
  m.vehicle->lag_free(m, s.y.data(), s.memory);
  s.t = t;
  return s;
}

}  // namespace

State static_equilibrium(const Model& m) { return solve_statics(m, 0.0, false); }

State static_equilibrium_at(const Model& m, double t, bool with_rail) { return solve_statics(m, t, with_rail, true); }

}  // namespace frate
