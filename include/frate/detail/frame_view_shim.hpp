#pragma once
// TEMPORARY (issue 13): FrameView as main's results.hpp defines it, for a tree whose
// results.hpp predates it. CMakeLists.txt defines FRATE_FRAMEVIEW_SHIM only when
// results.hpp lacks "struct FrameView"; once main's core lands this file is unused
// and can be deleted.

#include <span>

#include "frate/results.hpp"

#if defined(FRATE_FRAMEVIEW_SHIM)
namespace frate {
struct FrameView {
  double t = 0.0;
  std::span<const double> y, ydot, force, zi, zid;
};
}  // namespace frate
#endif
