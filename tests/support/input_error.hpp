#pragma once
// The message of the InputError a call throws, for tests of bad input.

#include <functional>
#include <string>

#include "core/errors.hpp"

namespace freshflow::testing {

/// What f's InputError says ("" when it throws none).
inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace freshflow::testing
