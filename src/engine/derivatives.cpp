// The one place where railcar physics meets the integrator: kinematics -> forces
// (the elements) -> equations of motion. Reconstruction FRATX1.md §5-§7, §14.

#include <cmath>

#include "elements/truck.hpp"
#include "frate/run.hpp"
#include "model/model_core.hpp"

namespace frate {

Workspace::Workspace(const Model& m) : force(m.n_force, 0.0) {}

void derivatives_from_forces(const Model& m, const double* y, const double* f,
                             const double* hunt, double* dydt) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  const double g = c.g;
  const int n = m.n_dof;
  // kinematic rows: d(disp)/dt = vel
  for (int k = 0; k < n; ++k) dydt[2 * k + 1] = y[2 * k];

  // trucks
  const int tx[2] = {d.x_b, d.x_a}, tz[2] = {d.z_b, d.z_a}, tp[2] = {d.phi_b, d.phi_a};
  for (int b = 0; b < 2; ++b) {
    const elements::TruckParams& p = c.truck[b];
    double gx, gz, gp;
    elements::truck_generalized(p, f + 6 * b, gx, gz, gp);
    dydt[2 * tx[b]] = (gx + hunt[b]) / p.mass;
    dydt[2 * tz[b]] = gz / p.mass - g;
    dydt[2 * tp[b]] = gp / p.roll_inertia;
  }

  // carbody: F4, F5, F6 of each truck act on it at the centre plate (y = ±L/2)
  const double f4 = f[3], f5 = f[4], f6 = f[5], f10 = f[9], f11 = f[10], f12 = f[11];
  double fx = f5 + f11, fz = f4 + f10;
  double mphi = f6 + f12 + c.cp_lever * (f5 + f11);
  double mtheta = c.half_l * (f4 - f10);
  double malpha = c.half_l * (f5 - f11);
  double q = c.c_z[0] * f4 + c.c_z[1] * f10 + c.c_x_force[0] * f5 + c.c_x_force[1] * f11 +
             c.c_phi[0] * f6 + c.c_phi[1] * f12;
  double q_lad = 0.0;
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    const double* fl = f + m.lading_force(i);  // forces on the lading: z, x, phi
    fx -= fl[1];
    fz -= fl[0];
    mphi += l.hl * fl[1] - l.rlad * fl[0] - fl[2];
    mtheta -= l.dlad * fl[0];
    malpha -= l.dlad * fl[1];
    q_lad += l.c_z * fl[0] + l.c_x * fl[1] + l.c_phi * fl[2];
    dydt[2 * m.lading_z(i)] = fl[0] / l.m - g;
    dydt[2 * m.lading_x(i)] = fl[1] / l.m;
    dydt[2 * m.lading_phi(i)] = fl[2] / l.inertia;
  }
  dydt[2 * d.x_c] = fx / c.m3;
  dydt[2 * d.z_c] = fz / c.m3 - g;
  dydt[2 * d.phi_c] = mphi / c.i3;
  dydt[2 * d.theta] = mtheta / c.i4;
  dydt[2 * d.alpha] = malpha / c.i5;
  // torsion mode, unit modal mass: η̈ = Q - 2ζωη̇ - ω²η
  if (c.has_mode) {
    q += c.lading_q_sign * q_lad;
    dydt[2 * d.eta] = q - c.two_zeta_omega * y[2 * d.eta] - c.omega2 * y[2 * d.eta + 1];
  } else {
    dydt[2 * d.eta] = 0.0;
    dydt[2 * d.eta + 1] = 0.0;
  }
}

void derivatives(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                 const double* y, double* dydt, Workspace& ws) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  auto vel = [y](int k) { return y[2 * k]; };
  auto dis = [y](int k) { return y[2 * k + 1]; };

  // rail inputs and creep forces: a function of t only
  if (ws.statics) {
    ws.zi.fill(0.0);
    ws.zid.fill(0.0);
    ws.hunt.fill(0.0);
    ws.cached_t = -1e300;
  } else if (t != ws.cached_t) {
    c.exc.evaluate(t, ws.zi.data(), ws.zid.data(), ws.hunt.data());
    ws.cached_t = t;
  }

  // the modal state the springs see (lagged by one evaluation when the switch asks)
  const double eta = dis(d.eta), etad = vel(d.eta);
  double ek = eta, ekd = etad;
  if (c.modal_lag && !ws.statics) {
    ek = ws.eta_lag[0];
    ekd = ws.etad_lag[0];
    ws.eta_lag[0] = eta;
    ws.etad_lag[0] = etad;
  }
  if (!c.has_mode) ek = ekd = 0.0;

  // carbody
  const double x3 = dis(d.x_c), z3 = dis(d.z_c), p3 = dis(d.phi_c), th = dis(d.theta), al = dis(d.alpha);
  const double x3d = vel(d.x_c), z3d = vel(d.z_c), p3d = vel(d.phi_c), thd = vel(d.theta), ald = vel(d.alpha);

  // trucks: springs 1-6 and 7-12
  const int tx[2] = {d.x_b, d.x_a}, tz[2] = {d.z_b, d.z_a}, tp[2] = {d.phi_b, d.phi_a};
  for (int b = 0; b < 2; ++b) {
    const double s = b == 0 ? 1.0 : -1.0;  // B truck at y = +L/2
    elements::TruckKinematics k;
    k.x = dis(tx[b]);
    k.z = dis(tz[b]);
    k.phi = dis(tp[b]);
    k.xd = vel(tx[b]);
    k.zd = vel(tz[b]);
    k.phid = vel(tp[b]);
    k.zi_left = ws.zi[3 * b];
    k.zi_lat = ws.zi[3 * b + 1];
    k.zi_right = ws.zi[3 * b + 2];
    k.zid_left = ws.zid[3 * b];
    k.zid_lat = ws.zid[3 * b + 1];
    k.zid_right = ws.zid[3 * b + 2];
    k.z_cp = z3 + s * c.half_l * th + c.c_z[b] * ek;
    k.zd_cp = z3d + s * c.half_l * thd + c.c_z[b] * ekd;
    k.x_cp = x3 + c.cp_lever * p3 + s * c.half_l * al + c.c_x_kin[b] * ek;
    k.xd_cp = x3d + c.cp_lever * p3d + s * c.half_l * ald + c.c_x_kin[b] * ekd;
    k.phi_cp = p3 + c.c_phi[b] * ek;
    k.phid_cp = p3d + c.c_phi[b] * ekd;
    elements::TruckMemory mem{slip[b].disr4, {slip[b].disr6, slip[b].side6}};
    if (ws.statics) {  // sliders unloaded: zero-force deflection follows the state
      mem.disr4 = k.z - k.z_cp;
      const double d6 = k.phi - k.phi_cp;
      const double gap = c.truck[b].roll.gap;
      if (std::abs(d6) > gap) mem.roll = {d6 - gap * elements::sign_of(d6), d6 > 0 ? 1 : -1};
    }
    const elements::TruckForces tf = elements::truck_forces(c.truck[b], k, mem);
    for (int j = 0; j < 6; ++j) ws.force[6 * b + j] = tf.f[j];
    ws.slip_next[b] = {tf.next.disr4, tf.next.roll.disr, tf.next.roll.side};
  }

  // ladings: springs at the lading c.g., forces on the lading
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    const int iz = m.lading_z(i), ix = m.lading_x(i), ip = m.lading_phi(i);
    const double zc = z3 + l.rlad * p3 + l.dlad * th + l.c_z * ek;
    const double xc = x3 - l.hl * p3 + l.dlad * al + l.c_x * ek;
    const double pc = p3 + l.c_phi * ek;
    double zcd = z3d + l.rlad * p3d + l.dlad * thd;
    double xcd = x3d - l.hl * p3d + l.dlad * ald;
    if (c.slot_slip) {
      zcd += (l.c_z - l.c_x) * ekd;  // the 1981 slot slip: X modal rate in the Z damper
    } else {
      zcd += l.c_z * ekd;
      xcd += l.c_x * ekd;
    }
    const double pcd = p3d + l.c_phi * ekd;
    double* fl = ws.force.data() + m.lading_force(i);
    fl[0] = l.z.force(zc - dis(iz), zcd - vel(iz));
    fl[1] = l.x.force(xc - dis(ix), xcd - vel(ix));
    fl[2] = l.phi.force(pc - dis(ip), pcd - vel(ip));
  }

  derivatives_from_forces(m, y, ws.force.data(), ws.hunt.data(), dydt);
}

}  // namespace frate
