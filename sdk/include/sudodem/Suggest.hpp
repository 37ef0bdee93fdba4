// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

/// "Did you mean" for messages: the kernel's own implementation, shared with plugins so that
/// every message suggests names the same way.
namespace sudodem {

/// Edit distance (Levenshtein), case-insensitive.
std::size_t editDistance(const std::string& a, const std::string& b);
/// The candidates closest to `word` (at most `count`), if close enough to be a likely typo.
std::vector<std::string> nearestNames(const std::string& word, const std::vector<std::string>& candidates,
                                      std::size_t count = 3);
/// " did you mean 'x'?" or "" when nothing is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);
std::string joinNames(const std::vector<std::string>& names, const std::string& sep = ", ");

/// The one form of every "unknown name" message:
///   `<what> '<name>'<context>; did you mean 'x'? (<listLabel>: a, b, c)`
/// e.g. unknownNameMessage("unknown parameter", "dampng", " of NewtonIntegrator", names).
/// The "; did you mean" part is left out when nothing is close; `emptyList` replaces the
/// parenthesis when `valid` is empty (e.g. "(no engine has a label)").
std::string unknownNameMessage(const std::string& what, const std::string& name, const std::string& context,
                               const std::vector<std::string>& valid, const std::string& listLabel = "valid",
                               const std::string& emptyList = "");
/// The same form when the names worth suggesting differ from those worth listing: an
/// expression may misspell a function too, but only the scene's variables are listed; an
/// empty `listed` with a non-empty `emptyList` ends the message with a pointer elsewhere
/// ("(sudodem-run --list shows every type)") instead of a long list.
std::string unknownNameMessage(const std::string& what, const std::string& name, const std::string& context,
                               const std::vector<std::string>& suggested, const std::vector<std::string>& listed,
                               const std::string& listLabel, const std::string& emptyList = "");

}  // namespace sudodem
