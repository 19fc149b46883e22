// Namelist lexer and parser: CDC `$NAME ... $` and Fortran 90 `&NAME ... /`.

#include <charconv>
#include <cmath>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/namelist.hpp"

namespace frate::namelist {

namespace {

// a repeat count above this cannot fit any FRATE array (the largest is 184)
constexpr std::int64_t max_repeat = 1'000'000;

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_letter(c) || is_digit(c) || c == '_'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool is_delimiter(char c) {
  return is_space(c) || c == ',' || c == '$' || c == '&' || c == '/' || c == '!' || c == '=' ||
         c == '(' || c == ')' || c == '\'' || c == '"';
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return u;
}

// a short printable excerpt of a token for messages
std::string excerpt(std::string_view s) {
  constexpr std::size_t max_len = 24;
  return s.size() <= max_len ? std::string(s) : std::string(s.substr(0, max_len)) + "...";
}

// strict Fortran numeric constant: [+-] (d+ [. d*] | . d+) [(E|D) [+-] d+]
bool classify_number(std::string_view w, Value& v) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  const std::size_t int_begin = i;
  while (i < w.size() && is_digit(w[i])) ++i;
  const std::size_t int_digits = i - int_begin;
  bool dot = false;
  std::size_t frac_digits = 0;
  if (i < w.size() && w[i] == '.') {
    dot = true;
    ++i;
    const std::size_t frac_begin = i;
    while (i < w.size() && is_digit(w[i])) ++i;
    frac_digits = i - frac_begin;
  }
  if (int_digits + frac_digits == 0) return false;
  bool exponent = false;
  if (i < w.size() && (w[i] == 'E' || w[i] == 'e' || w[i] == 'D' || w[i] == 'd')) {
    exponent = true;
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    const std::size_t exp_begin = i;
    while (i < w.size() && is_digit(w[i])) ++i;
    if (i == exp_begin) return false;
  }
  if (i != w.size()) return false;

  // from_chars takes no leading '+' and no D exponent
  std::string s(w[0] == '+' ? w.substr(1) : w);
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  if (!dot && !exponent) {
    v.kind = Value::Kind::integer;
    std::int64_t n = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
    if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) return false;
    v.integer = n;
    v.real = static_cast<double>(n);
    return true;
  }
  v.kind = Value::Kind::real;
  double x = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size() || !std::isfinite(x)) return false;
  v.real = x;
  return true;
}

bool classify_logical(std::string_view w, Value& v) {
  const std::string u = upper(w);
  if (u == ".T." || u == ".TRUE." || u == "T" || u == "TRUE") {
    v.kind = Value::Kind::logical;
    v.logical = true;
    return true;
  }
  if (u == ".F." || u == ".FALSE." || u == "F" || u == "FALSE") {
    v.kind = Value::Kind::logical;
    v.logical = false;
    return true;
  }
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  Deck run() {
    Deck deck;
    // a UTF-8 byte order mark is not part of the deck
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    for (;;) {
      skip_blank();
      if (eof()) break;
      const Cursor at = cur_;
      const char c = peek();
      if ((c == '$' || c == '&') && is_letter(peek(1))) {
        advance();
        const std::string name = upper(checked_name(read_ident(), at, {}));
        if (name == "END") continue;  // a $END after the groups
        if (deck.groups.size() >= k_max_groups)
          fail(at, {}, {}, fmt::format("more than {} namelist groups (a deck has four)", k_max_groups));
        Group g;
        g.name = name;
        g.line = at.line;
        g.column = at.column;
        parse_group(g);
        deck.groups.push_back(std::move(g));
        continue;
      }
      if (c == '$' || c == '&' || c == '/') {
        fail(at, {}, {}, fmt::format("stray '{}' outside a namelist group", c));
      }
      fail(at, {}, {},
           fmt::format("text outside a namelist group: '{}' (a group starts with $NAME or &NAME)",
                       excerpt(peek_word())));
    }
    deck.last_line = cur_.line;
    if (deck.groups.empty()) {
      fail({1, 1}, {}, {},
           "the deck is empty: no namelist groups (expected $CONTRL, $EXCIT, $VEHIC and $MODAL)");
    }
    return deck;
  }

 private:
  struct Cursor {
    int line = 1;
    int column = 1;
  };

  [[noreturn]] void fail(Cursor at, const std::string& group, const std::string& variable,
                         const std::string& problem) const {
    throw InputError({file_, at.line, at.column, group, variable}, problem);
  }

  bool eof() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void advance() {
    if (eof()) return;
    if (text_[pos_] == '\n') {
      ++cur_.line;
      cur_.column = 1;
    } else {
      ++cur_.column;
    }
    ++pos_;
  }

  // white space and `!` comments
  void skip_blank() {
    while (!eof()) {
      const char c = peek();
      if (is_space(c)) {
        advance();
      } else if (c == '!') {
        while (!eof() && peek() != '\n') advance();
      } else {
        break;
      }
    }
  }

  // a name no longer than k_max_name_chars, else an error quoting it
  std::string_view checked_name(std::string_view name, Cursor at, const std::string& group) const {
    if (name.size() > k_max_name_chars)
      fail(at, group, {}, fmt::format("a name longer than {} characters: '{}'", k_max_name_chars, quote40(name)));
    return name;
  }

  // counts the constants of the whole deck
  void count_value(Cursor at, const std::string& group, const std::string& var) {
    if (++values_ > k_max_values)
      fail(at, group, var, fmt::format("more than {} values in the deck (the largest array, COEF, has 184)",
                                       k_max_values));
  }

  std::string_view read_ident() {
    const std::size_t b = pos_;
    while (!eof() && is_ident_char(peek())) advance();
    return text_.substr(b, pos_ - b);
  }

  std::string_view read_word() {
    const std::size_t b = pos_;
    while (!eof() && !is_delimiter(peek())) advance();
    return text_.substr(b, pos_ - b);
  }

  std::string_view peek_word() const {
    std::size_t e = pos_;
    while (e < text_.size() && !is_delimiter(text_[e])) ++e;
    if (e == pos_) e = pos_ + 1;
    return text_.substr(pos_, e - pos_);
  }

  void parse_group(Group& g) {
    for (;;) {
      skip_blank();
      if (eof()) {
        fail({g.line, g.column}, g.name, {},
             fmt::format("the group is not closed: the file ends before its terminator "
                         "(end ${} with $ or $END, &{} with /)",
                         g.name, g.name));
      }
      const Cursor at = cur_;
      const char c = peek();
      if (c == '$' || c == '&') {
        advance();
        if (is_letter(peek())) {
          const std::string name = upper(read_ident());
          if (name == "END") {
            g.end_line = at.line;
            return;
          }
          fail(at, g.name, {},
               fmt::format("the group is not closed before ${} (end it with $ or /)", name));
        }
        g.end_line = at.line;
        return;
      }
      if (c == '/') {
        advance();
        g.end_line = at.line;
        return;
      }
      if (c == ',') {  // a stray separator between assignments
        advance();
        continue;
      }
      if (is_letter(c)) {
        parse_assignment(g);
        continue;
      }
      fail(at, g.name, {},
           fmt::format("expected a variable name, found '{}'", excerpt(peek_word())));
    }
  }

  void parse_subscripts(const Group& g, Assignment& a) {
    advance();  // (
    for (;;) {
      skip_blank();
      const Cursor at = cur_;
      const std::string_view w = read_word();
      if (w.empty()) {
        const char c = peek();
        if (c == ')' && a.subscripts.empty()) fail(at, g.name, a.name, "empty subscript '()'");
        fail(at, g.name, a.name,
             eof() ? std::string("unterminated subscript")
                   : fmt::format("malformed subscript: expected an integer, found '{}'", c));
      }
      Value v;
      if (w.find(':') != std::string_view::npos) {
        fail(at, g.name, a.name,
             fmt::format("array sections such as '{}' are not supported; give the first element",
                         excerpt(w)));
      }
      if (!classify_number(w, v) || v.kind != Value::Kind::integer) {
        fail(at, g.name, a.name,
             fmt::format("malformed subscript '{}': expected an integer", excerpt(w)));
      }
      a.subscripts.push_back(v.integer);
      if (a.subscripts.size() > 7) fail(at, g.name, a.name, "more than 7 subscripts");
      skip_blank();
      const Cursor sep = cur_;
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ')') {
        advance();
        return;
      }
      fail(sep, g.name, a.name,
           eof() ? std::string("unterminated subscript")
                 : fmt::format("malformed subscript: expected ',' or ')', found '{}'", peek()));
    }
  }

  std::string subscripted_name(const Assignment& a) const {
    if (a.subscripts.empty()) return a.name;
    std::string s = a.name + "(";
    for (std::size_t i = 0; i < a.subscripts.size(); ++i) {
      s += fmt::format("{}{}", i ? "," : "", a.subscripts[i]);
    }
    return s + ")";
  }

  // a quoted character constant, with '' or "" standing for the quote
  std::string read_character(const Group& g, const std::string& var) {
    const Cursor at = cur_;
    const char q = peek();
    advance();
    std::string s;
    for (;;) {
      if (eof() || peek() == '\n') fail(at, g.name, var, "unterminated character constant");
      const char c = peek();
      advance();
      if (c == q) {
        if (peek() == q) {
          s += q;
          advance();
          continue;
        }
        return s;
      }
      s += c;
    }
  }

  void parse_assignment(Group& g) {
    Assignment a;
    a.line = cur_.line;
    a.column = cur_.column;
    a.name = upper(checked_name(read_ident(), {a.line, a.column}, g.name));
    if (!eof() && !is_delimiter(peek())) {
      fail({a.line, a.column}, g.name, {},
           fmt::format("malformed variable name '{}'", quote40(a.name + excerpt(peek_word()))));
    }
    skip_blank();
    if (peek() == '(') {
      parse_subscripts(g, a);
      skip_blank();
    }
    const std::string var = subscripted_name(a);
    if (peek() != '=') {
      fail({a.line, a.column}, g.name, var, fmt::format("missing '=' after {}", var));
    }
    advance();

    bool after_separator = true;  // a ',' now would be a null value
    for (;;) {
      skip_blank();
      if (eof()) break;
      const Cursor at = cur_;
      const char c = peek();
      if (c == ',') {
        if (after_separator) {
          count_value(at, g.name, var);
          a.values.push_back(null_value(at));
        }
        after_separator = true;
        advance();
        continue;
      }
      if (c == '$' || c == '&' || c == '/') break;  // the group ends
      if (is_letter(c)) {
        // the next assignment, or a logical T/F written without dots
        const std::size_t save_pos = pos_;
        const Cursor save_cur = cur_;
        const std::string_view id = checked_name(read_ident(), at, g.name);
        if (!eof() && !is_delimiter(peek())) {
          pos_ = save_pos;
          cur_ = save_cur;
          const std::string_view w = read_word();
          Value v;
          if (!classify_logical(w, v)) {
            // `DÉLTAT=`: a malformed name of the next assignment, not a value of this one
            std::size_t e = pos_;
            while (e < text_.size() && is_space(text_[e])) ++e;
            if (e < text_.size() && (text_[e] == '=' || text_[e] == '(')) {
              fail(at, g.name, {},
                   fmt::format("malformed variable name '{}' (a name is ASCII letters, digits and _)",
                               quote40(w)));
            }
            fail(at, g.name, var, fmt::format("malformed value '{}'", excerpt(w)));
          }
          v.line = at.line;
          v.column = at.column;
          v.text = std::string(w);
          count_value(at, g.name, var);
          a.values.push_back(std::move(v));
          after_separator = false;
          continue;
        }
        const std::size_t end_pos = pos_;
        const Cursor end_cur = cur_;
        skip_blank();
        const char next = peek();
        if (next == '=' || next == '(') {
          pos_ = save_pos;
          cur_ = save_cur;
          break;
        }
        pos_ = end_pos;
        cur_ = end_cur;
        Value v;
        if (classify_logical(id, v)) {
          v.line = at.line;
          v.column = at.column;
          v.text = std::string(id);
          count_value(at, g.name, var);
          a.values.push_back(std::move(v));
          after_separator = false;
          continue;
        }
        const std::string name = upper(id);
        if (is_digit(next) || next == '.' || next == '+' || next == '-' || next == '\'' ||
            next == '"') {
          fail(at, g.name, name, fmt::format("missing '=' after {}", name));
        }
        fail(at, g.name, var,
             fmt::format("'{}' is not a constant (logical values are .TRUE., .FALSE., T or F)",
                         excerpt(id)));
      }
      if (c == '\'' || c == '"') {
        Value v;
        v.kind = Value::Kind::character;
        v.line = at.line;
        v.column = at.column;
        v.text = read_character(g, var);
        count_value(at, g.name, var);
        a.values.push_back(std::move(v));
        after_separator = false;
        continue;
      }
      const std::string_view w = read_word();
      if (w.empty()) fail(at, g.name, var, fmt::format("unexpected '{}' in the values", c));
      if (w.size() > k_max_constant_chars)
        fail(at, g.name, var,
             fmt::format("a constant longer than {} characters: '{}'", k_max_constant_chars, quote40(w)));
      count_value(at, g.name, var);
      a.values.push_back(parse_value(g, var, w, at));
      after_separator = false;
    }
    if (a.values.empty()) fail({a.line, a.column}, g.name, var, fmt::format("no value after '{}='", var));
    g.assignments.push_back(std::move(a));
  }

  static Value null_value(Cursor at) {
    Value v;
    v.kind = Value::Kind::null;
    v.line = at.line;
    v.column = at.column;
    return v;
  }

  // one word of a value list: a constant, or n*constant, or n* (n null values)
  Value parse_value(const Group& g, const std::string& var, std::string_view w, Cursor at) {
    Value v;
    v.line = at.line;
    v.column = at.column;
    const std::size_t star = w.find('*');
    std::string_view body = w;
    if (star != std::string_view::npos) {
      const std::string_view count = w.substr(0, star);
      Value n;
      if (count.empty() || !is_digit(count[0]) || !classify_number(count, n) ||
          n.kind != Value::Kind::integer) {
        fail(at, g.name, var,
             fmt::format("malformed repeat count in '{}' (write n*value with n a positive integer)",
                         excerpt(w)));
      }
      if (n.integer < 1) {
        fail(at, g.name, var, fmt::format("repeat count {} in '{}' must be at least 1", n.integer,
                                          excerpt(w)));
      }
      if (n.integer > max_repeat) {
        fail(at, g.name, var,
             fmt::format("repeat count {} is larger than any array", n.integer));
      }
      v.repeat = n.integer;
      body = w.substr(star + 1);
      if (body.empty()) {
        // n* before a quoted constant, else n null values
        if (peek() == '\'' || peek() == '"') {
          v.kind = Value::Kind::character;
          v.text = read_character(g, var);
          return v;
        }
        v.kind = Value::Kind::null;
        return v;
      }
    }
    v.text = std::string(body);
    if (classify_logical(body, v)) return v;
    if (classify_number(body, v)) return v;
    if (body[0] == '.' && body.size() > 1 && is_letter(body[1])) {
      fail(at, g.name, var,
           fmt::format("malformed logical constant '{}' (write .TRUE., .FALSE., .T. or .F.)",
                       excerpt(body)));
    }
    fail(at, g.name, var, fmt::format("malformed number '{}'", excerpt(body)));
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t values_ = 0;  // constants so far (k_max_values)
  Cursor cur_;
};

}  // namespace

Deck parse(std::string_view text, const std::string& file_name) {
  return Parser(text, file_name).run();
}

}  // namespace frate::namelist
