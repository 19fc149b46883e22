// FRATF1 (Section 5): the flatcar with its modes, the two trucks (the one truck model),
// the trailers' springs 13-28 and hitch roll moments, the ladings in the trailers.
// Reconstruction FRATF1.md §3 (modal locations), §5 (kinematics), §6 (equations), §7.

#include <cmath>

#include "engine/engine_detail.hpp"
#include "model/model_core.hpp"

namespace frate::detail {

namespace {

/// A pitched point: offset and rate coefficient. With trig kinematics a point at
/// (y ahead, h above) the c.g. moves by y·sinθ + h·(cosθ - 1)... written per use below.
struct Pitch {
  double s = 0.0, c = 1.0;  // sin θ, cos θ (linear: θ, 1)
  double theta = 0.0;
  bool trig = false;
  /// vertical motion of a point y ahead and `below` under the c.g. (positive below)
  double dz(double y, double below) const { return trig ? y * s + below * (1.0 - c) : y * theta; }
  /// its rate factor: d(dz)/dθ
  double dz_rate(double y, double below) const { return trig ? y * c + below * s : y; }
};

}  // namespace

void derivatives_fratf1(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                        const double* y, double* dydt, Workspace& ws, double* elastic) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  auto vel = [y](int k) { return y[2 * k]; };
  auto dis = [y](int k) { return y[2 * k + 1]; };
  rail_inputs(m, t, ws);

  // modal deflections and rates at the 18 attachment locations
  double mz[18], mzd[18];
  for (int loc = 0; loc < 18; ++loc) {
    double a = 0.0, b = 0.0;
    for (int md = 0; md < c.n_modes; ++md) {
      a += c.coef[md][loc] * dis(d.eta + md);
      b += c.coef[md][loc] * vel(d.eta + md);
    }
    mz[loc] = a;
    mzd[loc] = b;
  }

  // flatcar
  const double x3 = dis(d.x_c), z3 = dis(d.z_c), p3 = dis(d.phi_c), th = dis(d.theta), al = dis(d.alpha);
  const double x3d = vel(d.x_c), z3d = vel(d.z_c), p3d = vel(d.phi_c), thd = vel(d.theta), ald = vel(d.alpha);

  // trucks: centre plates linear in θ, modal locations 2-4 (B) and 7-9 (A)
  elements::TruckKinematics k[2];
  const int loc_z[2] = {1, 6}, loc_x[2] = {2, 7}, loc_p[2] = {3, 8};
  for (int b = 0; b < 2; ++b) {
    const double s = b == 0 ? 1.0 : -1.0;
    elements::TruckKinematics& q = k[b];
    truck_own_motion(d, b, y, ws.zi.data(), ws.zid.data(), q);
    q.z_cp = z3 + s * c.half_l * th + mz[loc_z[b]];
    q.zd_cp = z3d + s * c.half_l * thd + mzd[loc_z[b]];
    q.x_cp = x3 + c.cp_lever * p3 + s * c.half_l * al + mz[loc_x[b]];
    q.xd_cp = x3d + c.cp_lever * p3d + s * c.half_l * ald + mzd[loc_x[b]];
    q.phi_cp = p3 + mz[loc_p[b]];
    q.phid_cp = p3d + mzd[loc_p[b]];
  }
  truck_springs(*m.core, slip, k, ws);
  if (elastic)
    for (int b = 0; b < 2; ++b)
      *elastic += elements::truck_energy(c.truck[b], k[b], {slip[b].disr4, {slip[b].disr6, slip[b].side6}});
  // every other spring: force and, when asked, its energy at the same deflection
  auto spring = [elastic](const auto& e, double dd, double rate) {
    if (elastic) *elastic += e.energy(dd);
    return e.force(dd, rate);
  };

  // trailers: springs 13-20 (B), 21-28 (A); force = K·(lower - upper) + C·rate
  Pitch car{std::sin(th), std::cos(th), th, c.trig};
  double* f = ws.force.data();
  for (int j = 0; j < 2; ++j) {
    double* fj = f + 12 + 8 * j;
    double& mh = f[m.n_force - 2 + j];
    if (j >= c.n_trailers) {
      for (int q = 0; q < 8; ++q) fj[q] = 0.0;
      mh = 0.0;
      continue;
    }
    const TrailerCore& tr = c.trailer[j];
    const double x4 = dis(d.x_tandem[j]), z4 = dis(d.z_tandem[j]), p4 = dis(d.phi_tandem[j]);
    const double x4d = vel(d.x_tandem[j]), z4d = vel(d.z_tandem[j]), p4d = vel(d.phi_tandem[j]);
    const double x5 = dis(d.x_body[j]), z5 = dis(d.z_body[j]), p5 = dis(d.phi_body[j]);
    const double x5d = vel(d.x_body[j]), z5d = vel(d.z_body[j]), p5d = vel(d.phi_body[j]);
    const double tv = dis(d.pitch_body[j]), tvd = vel(d.pitch_body[j]);
    const double av = dis(d.yaw_body[j]), avd = vel(d.yaw_body[j]);
    Pitch body{std::sin(tv), std::cos(tv), tv, c.trig};
    // flatcar top surface, H/2 above its c.g.: z = Z3 + y·sinθ - (H/2)(1 - cosθ) + x·φ3 + modal
    auto car_z = [&](double yy, double xx, int loc, double& rate) {
      rate = z3d + car.dz_rate(yy, -c.h_half) * thd + xx * p3d + mzd[loc];
      return z3 + car.dz(yy, -c.h_half) + xx * p3 + mz[loc];
    };
    // lateral springs act at the tandem c.g. level, VH1/2 above the flatcar top
    const double lat_h = c.h_half + tr.vh1_half;
    auto car_x = [&](double yy, int loc, double& rate) {
      rate = x3d - lat_h * p3d + yy * ald + mzd[loc];
      return x3 - lat_h * p3 + yy * al + mz[loc];
    };
    // trailer bottom, VH/2 below its c.g.: z = Z5 + y·sinθV + (VH/2)(1 - cosθV) + x·φ5
    auto body_z = [&](double yy, double xx, double& rate) {
      rate = z5d + body.dz_rate(yy, tr.vh_half) * tvd + xx * p5d;
      return z5 + body.dz(yy, tr.vh_half) + xx * p5;
    };
    const double body_lat = tr.vh_half + tr.vh1_half;
    auto body_x = [&](double yy, double& rate) {
      rate = x5d + body_lat * p5d + yy * avd;
      return x5 + body_lat * p5 + yy * av;
    };
    double r1, r2;
    double a1 = car_z(tr.vl1, 0.0, tr.loc_hitch_z, r1), a2 = body_z(tr.vl4, 0.0, r2);
    fj[0] = spring(tr.hitch_z, a1 - a2, r1 - r2);  // F13
    a1 = car_x(tr.vl1, tr.loc_hitch_x, r1);
    a2 = body_x(tr.vl4, r2);
    fj[1] = spring(tr.hitch_x, a1 - a2, r1 - r2);  // F14
    a1 = car_z(tr.vl2, -tr.half_r5, tr.loc_tyre_left, r1);
    fj[2] = spring(tr.tyre_left, a1 - (z4 - tr.half_r5 * p4), r1 - (z4d - tr.half_r5 * p4d));  // F15
    a1 = car_x(tr.vl2, tr.loc_tyre_x, r1);
    fj[3] = spring(tr.tyre_x, a1 - x4, r1 - x4d);  // F16
    a1 = car_z(tr.vl2, tr.half_r5, tr.loc_tyre_right, r1);
    fj[4] = spring(tr.tyre_right, a1 - (z4 + tr.half_r5 * p4), r1 - (z4d + tr.half_r5 * p4d));  // F17
    a2 = body_z(-tr.vl3, -tr.half_r6, r2);
    fj[5] = spring(tr.susp_left, (z4 - tr.half_r6 * p4) - a2, (z4d - tr.half_r6 * p4d) - r2);  // F18
    a2 = body_x(-tr.vl3, r2);
    fj[6] = spring(tr.susp_x, x4 - a2, x4d - r2);  // F19
    a2 = body_z(-tr.vl3, tr.half_r6, r2);
    fj[7] = spring(tr.susp_right, (z4 + tr.half_r6 * p4) - a2, (z4d + tr.half_r6 * p4d) - r2);  // F20
    mh = spring(tr.hitch_roll, p3 + mz[tr.loc_hitch_phi] - p5, p3d + mzd[tr.loc_hitch_phi] - p5d);
    // ladings in this trailer, referenced to the trailer c.g. (rigid: no modal terms)
    for (int i = tr.lading_first; i < tr.lading_first + tr.lading_count; ++i) {
      const LadingCore& l = c.lading[i];
      double* fl = f + m.lading_force(i);
      const int iz = m.lading_z(i), ix = m.lading_x(i), ip = m.lading_phi(i);
      const double zc = z5 + body.dz(l.dlad, -l.hl) + l.rlad * p5;
      const double zcd = z5d + body.dz_rate(l.dlad, -l.hl) * tvd + l.rlad * p5d;
      const double xc = x5 - l.hl * p5 + l.dlad * av, xcd = x5d - l.hl * p5d + l.dlad * avd;
      fl[0] = spring(l.z, zc - dis(iz), zcd - vel(iz));
      fl[1] = spring(l.x, xc - dis(ix), xcd - vel(ix));
      fl[2] = spring(l.phi, p5 - dis(ip), p5d - vel(ip));
    }
  }
  eom_fratf1(m, y, f, ws.hunt.data(), dydt);
}

void eom_fratf1(const Model& m, const double* y, const double* f, const double* hunt, double* dydt) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  const double g = c.g;
  for (int k = 0; k < m.n_dof; ++k) dydt[2 * k + 1] = y[2 * k];

  truck_eom(c, d, f, hunt, dydt);

  // flatcar: the trucks' F4, F5, F6 at the centre plates (linear levers)
  const double f4 = f[3], f5 = f[4], f6 = f[5], f10 = f[9], f11 = f[10], f12 = f[11];
  const CentrePlateLoads cp = centre_plate_loads(c, f);
  double fx = cp.fx, fz = cp.fz, mphi = cp.mphi, mtheta = cp.mtheta, malpha = cp.malpha;
  // modal forces: COEF(loc)·(force on the flatcar), physical signs
  double q[4];
  for (int md = 0; md < 4; ++md) {
    const auto& co = c.coef[md];
    q[md] = co[1] * f4 + co[2] * f5 + co[3] * f6 + co[6] * f10 + co[7] * f11 + co[8] * f12;
  }

  for (int j = 0; j < 2; ++j) {
    const int xt = d.x_tandem[j], xb = d.x_body[j], zt = d.z_tandem[j], zb = d.z_body[j];
    const int pt = d.phi_tandem[j], pb = d.phi_body[j], tb = d.pitch_body[j], ab = d.yaw_body[j];
    if (j >= c.n_trailers) {  // absent trailer (NMAS 3 or 5): frozen
      for (int k : {xt, xb, zt, zb, pt, pb, tb, ab}) dydt[2 * k] = dydt[2 * k + 1] = 0.0;
      continue;
    }
    const TrailerCore& tr = c.trailer[j];
    const double* fj = f + 12 + 8 * j;
    const double f13 = fj[0], f14 = fj[1], f15 = fj[2], f16 = fj[3], f17 = fj[4], f18 = fj[5], f19 = fj[6],
                 f20 = fj[7];
    const double mh = f[m.n_force - 2 + j];
    // on the flatcar (reactions)
    fx -= f14 + f16;
    fz -= f13 + f15 + f17;
    mphi += (c.h_half + tr.vh1_half) * (f14 + f16) + tr.half_r5 * (f15 - f17) - mh;
    mtheta -= tr.vl1 * f13 + tr.vl2 * (f15 + f17);
    malpha -= tr.vl1 * f14 + tr.vl2 * f16;
    for (int md = 0; md < 4; ++md) {
      const auto& co = c.coef[md];
      q[md] -= co[tr.loc_hitch_z] * f13 + co[tr.loc_hitch_x] * f14 + co[tr.loc_tyre_left] * f15 +
               co[tr.loc_tyre_x] * f16 + co[tr.loc_tyre_right] * f17 + co[tr.loc_hitch_phi] * mh;
    }
    // tandem
    dydt[2 * xt] = (f16 - f19) / tr.m_tandem;
    dydt[2 * zt] = (f15 + f17 - f18 - f20) / tr.m_tandem - g;
    dydt[2 * pt] = (tr.half_r5 * (f17 - f15) + tr.half_r6 * (f18 - f20)) / tr.i_tandem;
    // trailer body, with its ladings
    double bx = f14 + f19, bz = f13 + f18 + f20;
    double bphi = (tr.vh_half + tr.vh1_half) * (f14 + f19) + tr.half_r6 * (f20 - f18) + mh;
    double bth = tr.vl4 * f13 - tr.vl3 * (f18 + f20);
    double bal = tr.vl4 * f14 - tr.vl3 * f19;
    for (int i = tr.lading_first; i < tr.lading_first + tr.lading_count; ++i) {
      const LadingCore& l = c.lading[i];
      const double* fl = f + m.lading_force(i);
      bx -= fl[1];
      bz -= fl[0];
      bphi += l.hl * fl[1] - l.rlad * fl[0] - fl[2];
      bth -= l.dlad * fl[0];
      bal -= l.dlad * fl[1];
      dydt[2 * m.lading_z(i)] = fl[0] * l.inv_m - g;
      dydt[2 * m.lading_x(i)] = fl[1] * l.inv_m;
      dydt[2 * m.lading_phi(i)] = fl[2] * l.inv_inertia;
    }
    dydt[2 * xb] = bx / tr.m_body;
    dydt[2 * zb] = bz / tr.m_body - g;
    dydt[2 * pb] = bphi / tr.i_roll;
    dydt[2 * tb] = bth / tr.i_pitch;
    dydt[2 * ab] = bal / tr.i_yaw;
  }
  dydt[2 * d.x_c] = fx * c.inv_m3;
  dydt[2 * d.z_c] = fz * c.inv_m3 - g;
  dydt[2 * d.phi_c] = mphi * c.inv_i3;
  dydt[2 * d.theta] = mtheta * c.inv_i4;
  dydt[2 * d.alpha] = malpha * c.inv_i5;
  for (int md = 0; md < 4; ++md) {
    const int e = d.eta + md;
    if (md < c.n_modes)
      dydt[2 * e] = q[md] - c.two_zeta_omega_m[md] * y[2 * e] - c.omega2_m[md] * y[2 * e + 1];
    else
      dydt[2 * e] = dydt[2 * e + 1] = 0.0;
  }
}

}  // namespace frate::detail
