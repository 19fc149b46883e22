#pragma once
// Namelist syntax: groups, names, subscripts and values, with the line and
// column of every token. No knowledge of the FRATE variables lives here; the
// typed reader (src/input) applies a parsed Deck to an Input.
//
// Accepted forms:
//   CDC:        $CONTRL RUNO=000.11, ... $      (a group may also end with $END)
//   Fortran 90: &CONTRL RUNO=0.11, ... /        (or &END)
// A $END or &END between groups is ignored. Names are case-insensitive and
// come back upper case. `!` starts a comment that runs to the end of the line.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace frate::namelist {

/// One constant of a value list, before typing.
struct Value {
  enum class Kind { integer, real, logical, character, null };
  Kind kind = Kind::null;
  double real = 0.0;          // integer and real constants
  std::int64_t integer = 0;   // integer constants
  bool logical = false;       // logical constants
  std::string text;           // the constant as written (without the repeat count)
  std::int64_t repeat = 1;    // n of `n*value`; 1 when there is none
  int line = 0;               // 1-based line of the constant (or of `n*`)
  int column = 0;             // 1-based column
};

/// `NAME = values` or `NAME(i[,j]) = values`.
struct Assignment {
  std::string name;           // upper case, without subscripts
  std::vector<std::int64_t> subscripts;  // 1-based as written; empty for the whole variable
  std::vector<Value> values;  // in order; repeat counts are not expanded
  int line = 0;               // of the name
  int column = 0;
};

/// `$NAME ... $` or `&NAME ... /`.
struct Group {
  std::string name;           // upper case
  std::vector<Assignment> assignments;
  int line = 0;               // of the `$NAME`
  int column = 0;
  int end_line = 0;           // of the terminator
};

/// A whole deck, the groups in file order.
struct Deck {
  std::vector<Group> groups;
  int last_line = 1;          // line count, for "missing group" messages
};

/// The documented limits of a deck (docs/reliability.md); anything longer is an
/// error quoting its first 40 characters. The 1981 decks are 80-column cards
/// and their names at most 6 letters, so these leave ample room.
inline constexpr std::size_t k_max_line_chars = 4096;      // one line
inline constexpr std::size_t k_max_name_chars = 31;        // a name (Fortran 90's limit)
inline constexpr std::size_t k_max_constant_chars = 100;   // a number or logical as written
inline constexpr std::size_t k_max_values = 100'000;       // constants in the whole deck
inline constexpr std::size_t k_max_groups = 64;            // groups in the whole deck

/// The first 40 characters of `s`, with "..." when there are more.
std::string quote40(std::string_view s);

/// Checks that `text` is text: no NUL or other control bytes (tab, CR, LF,
/// FF, VT allowed), valid UTF-8, no line longer than k_max_line_chars
/// characters. A leading UTF-8 byte order mark is allowed.
/// Throws InputError at the first offending byte.
void check_text(std::string_view text, const std::string& file_name);

/// Parses a deck (after check_text). Throws InputError with file, line and
/// column for: an empty deck, text outside a group, a group left open, a
/// missing `=`, a malformed number, logical, subscript or repeat count.
Deck parse(std::string_view text, const std::string& file_name);

}  // namespace frate::namelist
