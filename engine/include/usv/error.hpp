#pragma once
/// @file error.hpp
/// Errors of user input (files, command-line values). Thrown only by loaders and compilers,
/// never inside a step (docs/architecture.md#errors).

#include <stdexcept>
#include <string>

namespace usv {

/// A user-input error. The message names the source (file and line where known), the field
/// path, the offending value and the rule broken.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace usv
