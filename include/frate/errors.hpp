#pragma once
// The library's one exception hierarchy. Only the command (app/) turns these
// into messages and exit codes: InputError -> 2, NumericalError -> 3, else 1.

#include <stdexcept>
#include <string>

namespace frate {

/// Base of every error frate throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where in a deck something went wrong. Empty fields are left out of the message.
struct SourceLocation {
  std::string file;      // deck path as given
  int line = 0;          // 1-based, 0 when unknown
  int column = 0;        // 1-based, 0 when unknown
  std::string group;     // namelist group, e.g. "VEHIC"
  std::string variable;  // FORTRAN name, e.g. "K(4)"
};

/// A deck that cannot be read or accepted. what() is the full message:
/// "FILE:LINE: group VEHIC, variable K(4): what is wrong".
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& problem);
  const SourceLocation& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

/// A model that cannot be assembled from otherwise valid input.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A run that failed numerically (NaN or an unbounded state).
class NumericalError : public Error {
 public:
  NumericalError(double time_s, std::string dof, const std::string& problem);
  double time() const noexcept { return time_s_; }
  const std::string& dof() const noexcept { return dof_; }

 private:
  double time_s_;
  std::string dof_;
};

/// A run asked of the engine that it cannot hold (more frames than it keeps in memory).
/// Worded in engine terms; the input layer checks the same limits in deck terms first.
class CapacityError : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be written or read for reasons other than its content.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace frate
