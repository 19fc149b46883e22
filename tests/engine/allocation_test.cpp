// The integration loop allocates nothing: a run's allocation count does not depend on
// how many steps it takes when nothing is stored.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "model/fixtures.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace frate {
namespace {

long allocations_of_a_run(const Model& m, const RunOptions& o) {
  const long before = allocations.load();
  const Results r = run(m, o);
  EXPECT_FALSE(r.failure.has_value());
  return allocations.load() - before;
}

TEST(EngineAllocation, TheLoopAllocatesNothing) {
  for (Fidelity fid : {Fidelity::documented, Fidelity::compat1981}) {
    Input in = testing::fratx1_example();
    RunOptions o = run_options(in);
    o.debug_frames = false;
    o.store_from_s = 1e9;  // store nothing
    in.contrl.stoptm = 1.0;
    const Model short_run = build_model(in, compat_profile(fid, Program::FRATX1));
    in.contrl.stoptm = 3.0;
    const Model long_run = build_model(in, compat_profile(fid, Program::FRATX1));
    const long a = allocations_of_a_run(short_run, o);
    const long b = allocations_of_a_run(long_run, o);
    EXPECT_GT(a, 0);  // the counter works: the setup does allocate
    EXPECT_EQ(a, b) << fidelity_name(fid);
  }
}

}  // namespace
}  // namespace frate
