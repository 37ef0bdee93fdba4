// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>

namespace sudodem {

/// Thrown by a component's constructor or setup() for a parameter value its schema cannot
/// judge (a malformed recorder column, a grid count of zero). `pointer` is relative to the
/// component ("/columns/1"), so the user is shown exactly where the problem is.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string pointer, const std::string& message)
      : std::invalid_argument(message), pointer_(std::move(pointer)) {}
  const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

}  // namespace sudodem
