// A run is held in memory: decks whose schedule cannot fit are refused with a
// message, never a crash or an out-of-memory kill.

#include <gtest/gtest.h>

#include "frate/compat.hpp"
#include "frate/errors.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "input/deck_util.hpp"

namespace {

using frate::test::input_error;
using frate::test::x1_deck;

TEST(InputLimits, TooManySteps) {
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=1E-9, STOPTM=3.0,"}})),
            "t.nml:2: group CONTRL, variable STOPTM: value 3 is too long for DELTAT = 1e-09: the run "
            "would take 3e+09 steps, more than the 1E8 frate accepts");
}

TEST(InputLimits, DebugWindowTooLong) {
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=.00001, STOPTM=30., DEBUG=T, STARDB=0., STOPDB=20.,"}})),
            "t.nml:2: group CONTRL, variable STOPDB: value 20 makes the DEBUG window longer than 1E6 "
            "steps: every step in it is listed (Section 3.3.6 recommends DEBUG be used sparingly)");
}

TEST(InputLimits, ScheduleThatCannotBeStoredIsAnInputError) {
  frate::Input in = frate::parse_input(x1_deck(), "deck.nml");
  in.contrl.startm = 0.0;
  in.contrl.stoptm = 10001.0;  // 2,000,200 steps, every one stored
  in.contrl.iprint = 1;
  in.excit.fq = 20.0;  // IFQ = 1: NPRINT = 1
  try {
    (void)frate::run_options(in);
    FAIL() << "expected an InputError";
  } catch (const frate::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "deck.nml: group CONTRL, variable IPRINT: the run would store 2000201 frames, more than the "
                 "2000000 frate keeps in memory; raise IPRINT or STARTM, or shorten the DEBUG window");
  }
}

TEST(InputLimits, TheEngineRefusesInItsOwnTerms) {
  frate::Input in = frate::parse_input(x1_deck(), "deck.nml");
  in.contrl.startm = 0.0;
  in.contrl.stoptm = 10001.0;
  const frate::CompatProfile cp = frate::compat_profile(frate::Fidelity::documented, in.program);
  frate::RunOptions o = frate::run_options(in);
  o.print_every_steps = 1;  // a caller's own schedule, past what a run keeps
  try {
    (void)frate::run(in, cp, o);
    FAIL() << "expected a CapacityError";
  } catch (const frate::CapacityError& e) {
    EXPECT_STREQ(e.what(), "the run would store 2000201 frames, more than the 2000000 a run keeps in memory");
  }
}

}  // namespace

namespace {

TEST(InputLadings, NumberedFromOne) {
  std::string deck = frate::test::example("fradx1.nml");
  const std::string from = "MLAD = 19.43, 19.43, 19.43, 19.43,";
  deck.replace(deck.find(from), from.size(), "MLAD = 0., 19.43, 19.43, 19.43,");
  const std::string inlad = "INLAD = .171E5, .171E5, .171E5, .171E5,";
  deck.replace(deck.find(inlad), inlad.size(), "INLAD = 0., .171E5, .171E5, .171E5,");
  const std::string klad = "KLAD = .621E5, .690E4, .114E9,";
  deck.replace(deck.find(klad), klad.size(), "KLAD = 0., 0., 0.,");
  const std::string clad = "CLAD = 70., 52., .14E6,";
  deck.replace(deck.find(clad), clad.size(), "CLAD = 0., 0., 0.,");
  EXPECT_EQ(input_error(deck),
            "t.nml:36: group VEHIC, variable MLAD(1): value 0 leaves a gap: lading 2 has a mass, and "
            "ladings are numbered from 1 (MLAD(1..n) > 0): move it to number 1");
}

}  // namespace
