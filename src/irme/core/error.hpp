// irme/core/error.hpp — the one exception type for bad user input.
//
// irme has three error tiers (see docs/design.md):
//   1. a broken internal invariant is a bug: assert();
//   2. bad input (a missing field, a value out of range, a malformed file) throws
//      irme::InputError, which names the field or the file location and the value;
//      the CLI catches it, prints "error: <what()>" and exits with status 2;
//   3. a numerical outcome (a fit that does not converge) is data in a Summary struct,
//      never a silent NaN; the CLI turns an unusable outcome into exit status 3.
#pragma once

#include <stdexcept>
#include <string>

namespace irme {

class InputError : public std::runtime_error {
 public:
  // `where` names the field (a JSON pointer such as "/layers/2/poisson"), the CLI option
  // ("--temperature") or the file location ("fatigue.csv:17"); `message` says what is wrong,
  // including the offending value. what() is "<where>: <message>".
  InputError(std::string where, std::string message)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        where_(std::move(where)),
        message_(std::move(message)) {}

  const std::string& where() const noexcept { return where_; }
  // What is wrong, without the location (so a caller can name another location or add context
  // without parsing what()).
  const std::string& message() const noexcept { return message_; }

 private:
  std::string where_;
  std::string message_;
};

// A numerical outcome that cannot be reported as a number (an overflow, a non-finite result
// about to be written). The CLI prints "error: <what()>" and exits with status 3; nothing is
// written (the shared CSV and JSON writers throw it before any file is touched).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace irme
