// The namelist syntax layer: forms, constants, repeat counts, locations, errors.

#include <gtest/gtest.h>

#include <cmath>

#include "frate/errors.hpp"
#include "frate/namelist.hpp"
#include "input/deck_util.hpp"

namespace frate::namelist {
namespace {

using Kind = Value::Kind;

Deck parse_text(const std::string& text) {
  check_text(text, "t.nml");
  return parse(text, "t.nml");
}

// what() of the InputError for `text`, or "no error"
std::string syntax_error(const std::string& text) {
  try {
    (void)parse_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_SYNTAX_ERROR(text, msg)                      \
  do {                                                      \
    EXPECT_THROW((void)parse_text(text), ::frate::InputError); \
    EXPECT_EQ(syntax_error(text), (msg));                   \
  } while (0)

const Value& only_value(const Deck& d) {
  return d.groups.at(0).assignments.at(0).values.at(0);
}

TEST(NamelistSyntax, BothExampleDecksParse) {
  for (const char* name : {"fradx1.nml", "fradf1.nml"}) {
    const Deck d = parse_text(test::example(name));
    ASSERT_EQ(d.groups.size(), 4u) << name;
    EXPECT_EQ(d.groups[0].name, "CONTRL");
    EXPECT_EQ(d.groups[1].name, "EXCIT");
    EXPECT_EQ(d.groups[2].name, "VEHIC");
    EXPECT_EQ(d.groups[3].name, "MODAL");
  }
}

TEST(NamelistSyntax, CdcGroupsWithDollarAndEnd) {
  const Deck d = parse_text("$CONTRL RUNO=1.,$\n$EXCIT FQ=2. $END\n$VEHIC $\n$MODAL NMODES=0,\n$END\n$END\n");
  ASSERT_EQ(d.groups.size(), 4u);
  EXPECT_EQ(d.groups[0].end_line, 1);
  EXPECT_EQ(d.groups[1].assignments.at(0).name, "FQ");
  EXPECT_TRUE(d.groups[2].assignments.empty());
  EXPECT_EQ(d.groups[3].end_line, 5);
}

TEST(NamelistSyntax, Fortran90Form) {
  const Deck d = parse_text("&contrl runo=0.11, stoptm=3 /\n&EXCIT fq=1.0 &END\n");
  ASSERT_EQ(d.groups.size(), 2u);
  EXPECT_EQ(d.groups[0].name, "CONTRL");
  EXPECT_EQ(d.groups[0].assignments.at(1).name, "STOPTM");
  EXPECT_EQ(d.groups[1].assignments.at(0).values.at(0).real, 1.0);
}

TEST(NamelistSyntax, NamesAreCaseInsensitive) {
  const Deck d = parse_text("$Contrl DeltaT=.005 $");
  EXPECT_EQ(d.groups.at(0).name, "CONTRL");
  EXPECT_EQ(d.groups.at(0).assignments.at(0).name, "DELTAT");
}

TEST(NamelistSyntax, RealConstants) {
  const std::vector<std::pair<std::string, double>> cases{
      {"1.", 1.0},       {".5", 0.5},       {"000.11", 0.11}, {"-0.", -0.0},   {".91E5", 91000.0},
      {"1.E-3", 1e-3},   {"1D-3", 1e-3},    {"1d+3", 1e3},    {"+2.5", 2.5},   {"-.7500E+02", -75.0},
      {"1.0e0", 1.0},    {"5E2", 500.0},
  };
  for (const auto& [text, value] : cases) {
    const Value v = only_value(parse_text("$G X=" + text + " $"));
    EXPECT_EQ(v.kind, Kind::real) << text;
    EXPECT_DOUBLE_EQ(v.real, value) << text;
    EXPECT_EQ(v.text, text);
  }
  EXPECT_TRUE(std::signbit(only_value(parse_text("$G X=-0. $")).real));
}

TEST(NamelistSyntax, IntegerConstants) {
  const Value v = only_value(parse_text("$G N=500 $"));
  EXPECT_EQ(v.kind, Kind::integer);
  EXPECT_EQ(v.integer, 500);
  EXPECT_EQ(only_value(parse_text("$G N=-3 $")).integer, -3);
  EXPECT_EQ(only_value(parse_text("$G N=+7 $")).integer, 7);
}

TEST(NamelistSyntax, LogicalConstants) {
  const std::vector<std::pair<std::string, bool>> cases{
      {".T.", true}, {".F.", false}, {".TRUE.", true}, {".FALSE.", false}, {"T", true},
      {"F", false},  {".t.", true},  {"f", false},     {"TRUE", true},     {".false.", false},
  };
  for (const auto& [text, value] : cases) {
    const Value v = only_value(parse_text("$G L=" + text + ", $"));
    EXPECT_EQ(v.kind, Kind::logical) << text;
    EXPECT_EQ(v.logical, value) << text;
  }
}

TEST(NamelistSyntax, BareLogicalThenNextName) {
  const Deck d = parse_text("$G A=T B=F, C=1 $");
  ASSERT_EQ(d.groups.at(0).assignments.size(), 3u);
  EXPECT_TRUE(d.groups[0].assignments[0].values.at(0).logical);
  EXPECT_FALSE(d.groups[0].assignments[1].values.at(0).logical);
}

TEST(NamelistSyntax, RepeatCounts) {
  const Deck d = parse_text("$G M=2*22.28,297.41, L=3*.T., N=4*0 $");
  const auto& as = d.groups.at(0).assignments;
  EXPECT_EQ(as.at(0).values.at(0).repeat, 2);
  EXPECT_DOUBLE_EQ(as[0].values[0].real, 22.28);
  EXPECT_EQ(as[0].values.at(1).repeat, 1);
  EXPECT_EQ(as.at(1).values.at(0).repeat, 3);
  EXPECT_TRUE(as[1].values[0].logical);
  EXPECT_EQ(as.at(2).values.at(0).kind, Kind::integer);
  EXPECT_EQ(as[2].values[0].repeat, 4);
}

TEST(NamelistSyntax, NullValues) {
  const Deck d = parse_text("$G A=1.,,3., B=,2 C=2* $");
  const auto& vs = d.groups.at(0).assignments;
  ASSERT_EQ(vs.at(0).values.size(), 3u);
  EXPECT_EQ(vs[0].values[1].kind, Kind::null);
  ASSERT_EQ(vs.at(1).values.size(), 2u);
  EXPECT_EQ(vs[1].values[0].kind, Kind::null);
  EXPECT_EQ(vs.at(2).values.at(0).kind, Kind::null);
  EXPECT_EQ(vs[2].values[0].repeat, 2);
}

TEST(NamelistSyntax, SubscriptsAndColumns) {
  const Deck d = parse_text("$MODAL\n  COEF(1, 2)=.1,\n  .2, K (4) = 5. $");
  const auto& a = d.groups.at(0).assignments.at(0);
  EXPECT_EQ(a.name, "COEF");
  EXPECT_EQ(a.subscripts, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(a.line, 2);
  EXPECT_EQ(a.column, 3);
  ASSERT_EQ(a.values.size(), 2u);
  EXPECT_EQ(a.values[1].line, 3);
  EXPECT_EQ(a.values[1].column, 3);
  EXPECT_EQ(d.groups[0].assignments.at(1).subscripts, (std::vector<std::int64_t>{4}));
}

TEST(NamelistSyntax, ValuesContinueOverLinesAndComments) {
  const Deck d = parse_text("! a deck\n$VEHIC ! masses follow\nM = 1.,  ! truck B\n  2.,\n\n  3.\n$\n");
  const auto& a = d.groups.at(0).assignments.at(0);
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_EQ(a.values[2].line, 6);
  EXPECT_EQ(d.groups[0].line, 2);
}

TEST(NamelistSyntax, CharacterConstant) {
  const Value v = only_value(parse_text("$G S='it''s' $"));
  EXPECT_EQ(v.kind, Kind::character);
  EXPECT_EQ(v.text, "it's");
}

TEST(NamelistSyntax, ByteOrderMarkAndCrLf) {
  const Deck d = parse_text("\xEF\xBB\xBF$G\r\nA=1.,\r\n$\r\n");
  EXPECT_EQ(d.groups.at(0).assignments.at(0).values.at(0).line, 2);
}

// errors, each with its exact message
TEST(NamelistErrors, MalformedNumber) {
  EXPECT_SYNTAX_ERROR("$CONTRL\nSTOPTM=0.0.,\n$", "t.nml:2:8: group CONTRL, variable STOPTM: malformed number '0.0.'");
  EXPECT_SYNTAX_ERROR("$G X=1.E $", "t.nml:1:6: group G, variable X: malformed number '1.E'");
  EXPECT_SYNTAX_ERROR("$G X=1E999 $", "t.nml:1:6: group G, variable X: malformed number '1E999'");
  EXPECT_SYNTAX_ERROR("$G K(2)=1.5x $", "t.nml:1:9: group G, variable K(2): malformed number '1.5x'");
}

TEST(NamelistErrors, MalformedLogical) {
  EXPECT_SYNTAX_ERROR("$G L=.TRU. $",
                      "t.nml:1:6: group G, variable L: malformed logical constant '.TRU.' (write .TRUE., "
                      ".FALSE., .T. or .F.)");
  EXPECT_SYNTAX_ERROR("$G L=YES, $",
                      "t.nml:1:6: group G, variable L: 'YES' is not a constant (logical values are "
                      ".TRUE., .FALSE., T or F)");
}

TEST(NamelistErrors, MissingEquals) {
  EXPECT_SYNTAX_ERROR("$CONTRL\nSTOPTM 3.0\n$", "t.nml:2:1: group CONTRL, variable STOPTM: missing '=' after STOPTM");
  EXPECT_SYNTAX_ERROR("$CONTRL IPRINT=2,\n IPLOT 1,2 $",
                      "t.nml:2:2: group CONTRL, variable IPLOT: missing '=' after IPLOT");
  EXPECT_SYNTAX_ERROR("$G K(3) 1. $", "t.nml:1:4: group G, variable K(3): missing '=' after K(3)");
}

TEST(NamelistErrors, GroupLeftOpen) {
  EXPECT_SYNTAX_ERROR("$CONTRL\nRUNO=1.,\n",
                      "t.nml:1:1: group CONTRL: the group is not closed: the file ends before its terminator "
                      "(end $CONTRL with $ or $END, &CONTRL with /)");
  EXPECT_SYNTAX_ERROR("$CONTRL\nRUNO=1.,\n$EXCIT\nFQ=1.$\n",
                      "t.nml:3:1: group CONTRL: the group is not closed before $EXCIT (end it with $ or /)");
}

TEST(NamelistErrors, TextOutsideGroups) {
  EXPECT_SYNTAX_ERROR("READY.\n$CONTRL $",
                      "t.nml:1:1: text outside a namelist group: 'READY.' (a group starts with $NAME or &NAME)");
  EXPECT_SYNTAX_ERROR("$CONTRL $\n$ \n", "t.nml:2:1: stray '$' outside a namelist group");
}

TEST(NamelistErrors, EmptyDeck) {
  EXPECT_SYNTAX_ERROR("", "t.nml:1:1: the deck is empty: no namelist groups (expected $CONTRL, $EXCIT, $VEHIC and $MODAL)");
  EXPECT_SYNTAX_ERROR("  \n! only a comment\n\n",
                      "t.nml:1:1: the deck is empty: no namelist groups (expected $CONTRL, $EXCIT, $VEHIC and $MODAL)");
}

TEST(NamelistErrors, NotText) {
  EXPECT_SYNTAX_ERROR(std::string("$CONTRL\nRU\0NO=1.$", 17), "t.nml:2:3: the deck is not text: byte 0x00 (NUL) (a binary file?)");
  EXPECT_SYNTAX_ERROR("$CONTRL\n\x7f" "ELF", "t.nml:2:1: the deck is not text: byte 0x7F (a binary file?)");
  EXPECT_SYNTAX_ERROR("$CONTRL RUNO=1. \xff\xfe $", "t.nml:1:17: the deck is not text: byte 0xFF is not valid UTF-8");
  EXPECT_SYNTAX_ERROR("$G\n\xc3", "t.nml:2:1: the deck is not text: byte 0xC3 is not valid UTF-8");
  // UTF-8 text in a comment is fine
  EXPECT_NO_THROW((void)parse_text("$G A=1. $ ! caf\xc3\xa9\n"));
}

TEST(NamelistErrors, RepeatCounts) {
  EXPECT_SYNTAX_ERROR("$G A=0*1. $", "t.nml:1:6: group G, variable A: repeat count 0 in '0*1.' must be at least 1");
  EXPECT_SYNTAX_ERROR("$G A=x*1. $",
                      "t.nml:1:6: group G, variable A: malformed value 'x*1.'");
  EXPECT_SYNTAX_ERROR("$G A=2.5*1. $",
                      "t.nml:1:6: group G, variable A: malformed repeat count in '2.5*1.' (write n*value with n a "
                      "positive integer)");
  EXPECT_SYNTAX_ERROR("$G A=99999999999*1. $",
                      "t.nml:1:6: group G, variable A: repeat count 99999999999 is larger than any array");
}

TEST(NamelistErrors, Subscripts) {
  EXPECT_SYNTAX_ERROR("$G K(x)=1. $", "t.nml:1:6: group G, variable K: malformed subscript 'x': expected an integer");
  EXPECT_SYNTAX_ERROR("$G K(1:3)=1. $",
                      "t.nml:1:6: group G, variable K: array sections such as '1:3' are not supported; give the "
                      "first element");
  EXPECT_SYNTAX_ERROR("$G K()=1. $", "t.nml:1:6: group G, variable K: empty subscript '()'");
  EXPECT_SYNTAX_ERROR("$G K(1", "t.nml:1:7: group G, variable K: unterminated subscript");
}

TEST(NamelistErrors, OtherTokens) {
  EXPECT_SYNTAX_ERROR("$G A= $", "t.nml:1:4: group G, variable A: no value after 'A='");
  EXPECT_SYNTAX_ERROR("$G A=1.,=2. $", "t.nml:1:9: group G, variable A: unexpected '=' in the values");
  EXPECT_SYNTAX_ERROR("$G 1.5 $", "t.nml:1:4: group G: expected a variable name, found '1.5'");
  EXPECT_SYNTAX_ERROR("$G S='abc\n$", "t.nml:1:6: group G, variable S: unterminated character constant");
  EXPECT_SYNTAX_ERROR("$G A.B=1 $", "t.nml:1:4: group G: malformed variable name 'A.B'");
}

}  // namespace
}  // namespace frate::namelist
