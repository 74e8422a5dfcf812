#pragma once
// The message of the exception a piece of code throws, for tests of one-line errors.
#include <string>

#include "core/error.h"

namespace fieldcov::testing {

/// The what() of the `Error` `f()` throws; "" when it throws none.
template <class Error, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The what() of the core::InputError `f()` throws; "" when it throws none.
template <class F>
std::string input_error(F&& f) {
  return error_of<core::InputError>(f);
}

}  // namespace fieldcov::testing
