// Garbage in is an error naming what is wrong; hostile sizes are bounded.

#include <gtest/gtest.h>

#include <string>

#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/namelist.hpp"
#include "frate/output.hpp"
#include "input/deck_util.hpp"

namespace {

using frate::test::input_error;
using frate::test::x1_deck;

TEST(HostileInput, DeltatNotBelowTheStoredWindow) {
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=5., STOPTM=3.0,"}})),  // STARTM = 2 by default
            "t.nml:2: group CONTRL, variable DELTAT: value 5 must be smaller than STOPTM - STARTM = 1 s: the "
            "run would store no frame between STARTM and STOPTM");
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=.005, STOPTM=3.0, STARTM=3.0,"}})),
            "t.nml:2: group CONTRL, variable DELTAT: value 0.005 must be smaller than STOPTM - STARTM = 0 s: "
            "the run would store no frame between STARTM and STOPTM");
}

TEST(HostileInput, APrintIntervalWithNoFrameInTheWindow) {
  // NPRINT = IPRINT * IFQ = 100 * 10 steps = 5 s: no multiple of 5 s in 2.1..4.9
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=.005, STOPTM=4.9, STARTM=2.1, IPRINT=100,"}, {5, "FQ=0.1,"}})),
            "t.nml:2: group CONTRL, variable IPRINT: value 100 gives a print interval NPRINT = 1000 steps = 5 s "
            "(Table 3-2) longer than STARTM..STOPTM: no frame would be stored; lower IPRINT or widen the window");
}

TEST(HostileInput, TheDebugWindowNamesStardbWhenItIsAtFault) {
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=.005, STOPTM=3.0, DEBUG=T, STARDB=-1E9, STOPDB=.01,"}})),
            "t.nml:2: group CONTRL, variable STARDB: value -1000000000 makes the DEBUG window longer than 1E6 "
            "steps: every step in it is listed (Section 3.3.6 recommends DEBUG be used sparingly)");
}

TEST(HostileInput, AMalformedNameIsNotReportedAsTheVariableBeforeIt) {
  EXPECT_EQ(input_error(x1_deck({{2, "STOPTM=3.0, D\xC3\x89LTAT=.005,"}})),
            "t.nml:2:13: group CONTRL: malformed variable name 'D\xC3\x89LTAT' (a name is ASCII letters, digits and _)");
}

TEST(HostileInput, ATinyFrequencyDoesNotOverflowTheSchedule) {
  frate::Input in = frate::parse_input(x1_deck(), "t.nml");
  in.excit.fq = 1e-300;  // 16 / FQ = 1.6e301, far beyond an int
  EXPECT_EQ(frate::frequency_print_factor(in), 10);
  in.excit.fq = 1e300;
  EXPECT_EQ(frate::frequency_print_factor(in), 1);
}

TEST(HostileInput, ANameLongerThan31CharactersIsQuotedBy40) {
  const std::string name(4000, 'A');  // a longer one is a line too long
  const std::string deck = "$CONTRL " + name + "=1 $\n";
  const std::string msg = input_error(deck);
  EXPECT_EQ(msg, "t.nml:1:9: group CONTRL: a name longer than 31 characters: '" + std::string(40, 'A') + "...'");
}

TEST(HostileInput, ALineLongerThan4096CharactersIsAnError) {
  const std::string deck = "$CONTRL DELTAT=" + std::string(5000, ',') + " $\n";
  EXPECT_EQ(input_error(deck), "t.nml:1: line 1 is longer than 4096 characters: '$CONTRL DELTAT=" +
                                   std::string(25, ',') + "...'");
}

TEST(HostileInput, AConstantLongerThan100CharactersIsAnError) {
  const std::string digits(150, '1');
  EXPECT_EQ(input_error(x1_deck({{2, "DELTAT=.005, STOPTM=" + digits + ","}})),
            "t.nml:2:21: group CONTRL, variable STOPTM: a constant longer than 100 characters: '" +
                std::string(40, '1') + "...'");
}

TEST(HostileInput, MoreThan100000ValuesIsAnError) {
  std::string deck = "$CONTRL\n";
  for (int i = 0; i < 120; ++i) deck += "K=" + std::string(2000, ',') + "\n";
  deck += "$\n";
  const std::string msg = input_error(deck);
  EXPECT_NE(msg.find("group CONTRL, variable K: more than 100000 values in the deck (the largest array, COEF, "
                     "has 184)"),
            std::string::npos)
      << msg;
}

TEST(HostileInput, Quote40KeepsWholeCharacters) {
  EXPECT_EQ(frate::namelist::quote40("short"), "short");
  const std::string e = "\xC3\x89";  // É, two bytes
  std::string s;
  for (int i = 0; i < 50; ++i) s += e;
  std::string want;
  for (int i = 0; i < 40; ++i) want += e;
  EXPECT_EQ(frate::namelist::quote40(s), want + "...");
}

}  // namespace
