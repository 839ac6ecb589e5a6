// tests/support/error_message.hpp — the text of the irme::InputError a callable throws.
#pragma once

#include <string>

#include "irme/core/error.hpp"

namespace irme::test {

// Calls f(); returns what() of the InputError it throws, or "(no exception)".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace irme::test
