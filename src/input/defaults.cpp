#include "frate/input.hpp"

namespace frate {

std::string_view program_name(Program p) {
  return p == Program::FRATX1 ? "FRATX1" : "FRATF1";
}

Input make_defaults(Program program) {
  const bool x1 = program == Program::FRATX1;
  Input in;
  in.program = program;
  in.contrl.iplot.assign(x1 ? 15 : 20, 0);
  in.vehic.m.assign(x1 ? 3 : 7, 0.0);
  in.vehic.inert.assign(x1 ? 5 : 13, 0.0);
  in.vehic.k.assign(x1 ? 12 : 28, 0.0);
  in.vehic.c.assign(x1 ? 12 : 28, 0.0);
  in.modal.coef.assign(x1 ? 0 : 46 * 4, 0.0);
  // FRATX1 has one mode, its torsion mode: the 1981 echo prints ZETA(2..4) as 0.000
  // (Fig. 4.6, ERRATA section 6), not Table 3-5's 4 x 0.005
  if (x1) in.modal.zeta = {0.005, 0.0, 0.0, 0.0};
  return in;
}

}  // namespace frate
