#pragma once
// The narrow view of a Model and a frame that the vehicles' channel tables
// (src/vehicles/<program>/channels.cpp) use: DOF values by Appendix B number, spring
// forces by Section 4.1 number, the profile's constants. Geometry and kinematics are the
// vehicle's own.

#include "frate/input.hpp"
#include "frate/results.hpp"

namespace frate {
struct Model;
}

namespace frate::view {

/// FRATX1 DOF numbers of Appendix B (1-based).
enum Dof : int { X1 = 1, X2, X3, Z1, Z2, Z3, PHI1, PHI2, PHI3, THETA, ALPHA, ETA1 };

double gravity(const Model& m);       // in/s^2
double deg_per_rad(const Model& m);   // 57.296 in compat 1981, 180/pi otherwise

/// DOF number of lading i (1..n_lading) component c (0 = Z, 1 = X, 2 = phi); 0 when absent.
int lading_dof(const Model& m, int lading, int component);

// values of a frame; dof is 1-based, 0 gives 0
double disp(const Model& m, const FrameView& f, int dof);
double vel(const Model& m, const FrameView& f, int dof);
double acc(const Model& m, const FrameView& f, int dof);
double spring_force(const Model& m, const FrameView& f, int spring);  // F(spring), 1-based
double zi(const FrameView& f, int i);                                 // ZI(i), 1-based

}  // namespace frate::view
