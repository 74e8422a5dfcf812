#pragma once
// The message of the core::InputError a piece of code throws, for tests of one-line errors.
#include <string>

#include "core/error.h"

namespace fieldcov::testing {

/// The what() of the core::InputError `f()` throws; "" when it throws none.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace fieldcov::testing
