// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <exception>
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

/// A run whose state went non-finite (it "blew up"): the CLI prints the message and exits
/// with status 3 (exit_status::blowUp), after writing the outputs of the steps before.
class BlowUpError : public std::runtime_error {
 public:
  BlowUpError(long long step, const std::string& message) : std::runtime_error(message), step_(step) {}
  /// The step (Scene::iter) during which the state went bad.
  long long step() const { return step_; }

 private:
  long long step_;
};

/// Exit statuses of the command-line programs (docs/user-guide.md, "Errors and exit codes").
namespace exit_status {
constexpr int ok = 0;
constexpr int runError = 1;  ///< anything else that ends a run: an I/O failure, a bug
constexpr int badInput = 2;
constexpr int blowUp = 3;
}  // namespace exit_status

/// What reportException() makes of a std::runtime_error that is not an InputError.
enum class RuntimeErrors {
  Rethrow,  ///< not the user's input: the caller rethrows it
  AsInput   ///< the user's setup (an output file that cannot be opened): a problem at the pointer
};

/// The one mapping from what a component throws while it is built, set up or checked to the
/// problems the user is shown (and the exit status 2 of bad input):
///   InputError          its problems, each under `pointer` (their own pointers appended);
///   ParamError          at `pointer` + its pointer, as "<context>: <what>";
///   std::invalid_argument (and with RuntimeErrors::AsInput std::runtime_error)
///                       at `pointer`, as "<context>: <what>".
/// `context` names the component (its type name); empty: the message alone. Returns false,
/// recording nothing, for any other exception: the caller rethrows it (`throw;`).
bool reportException(Diagnostics& diag, const std::string& pointer, const std::string& context,
                     const std::exception& error, RuntimeErrors runtime = RuntimeErrors::Rethrow);

/// What a command-line program does with the exception that ends it: prints it to stderr
/// (an InputError one problem per line, anything else as "error: <what>") and returns the
/// exit status: 2 for bad input, 3 for a run that blew up, else 1.
int reportFatal(const std::exception& error);

/// Escapes a key for use in a JSON pointer.
std::string pointerEscape(const std::string& key);

}  // namespace sudodem
