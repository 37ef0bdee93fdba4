// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sudodem/Suggest.hpp"

namespace sudodem {

/// One problem in the user's input, located by file and JSON pointer.
struct Problem {
  std::string file;
  std::string pointer;  ///< RFC 6901, "" for the whole document
  std::string message;
  std::string format() const;
};

/// Collects every problem of a pass, so the user sees all of them at once.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file = {}) : file_(std::move(file)) {}
  void error(const std::string& pointer, const std::string& message) { problems_.push_back({file_, pointer, message}); }
  bool ok() const { return problems_.empty(); }
  const std::vector<Problem>& problems() const { return problems_; }
  /// Re-points problems recorded since `from` at `pointer` from `oldPointer`.
  void repoint(std::size_t from, const std::string& oldPointer, const std::string& pointer) {
    for (std::size_t i = from; i < problems_.size(); ++i) {
      if (problems_[i].pointer == oldPointer) problems_[i].pointer = pointer;
    }
  }
  const std::string& file() const { return file_; }
  /// Throws InputError if any problem was recorded.
  void throwIfAny() const;

 private:
  std::string file_;
  std::vector<Problem> problems_;
};

/// Bad input: the CLI prints every problem and exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  InputError(const std::string& file, const std::string& pointer, const std::string& message)
      : InputError(std::vector<Problem>{{file, pointer, message}}) {}
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

/// Escapes a key for use in a JSON pointer.
std::string pointerEscape(const std::string& key);

}  // namespace sudodem
