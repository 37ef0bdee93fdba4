// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Diagnostics.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <numeric>

#include "sudodem/ParamError.hpp"

namespace sudodem {

std::string Problem::format() const {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (!pointer.empty()) where += ":" + pointer;
  return "error: " + where + ": " + message;
}

void Diagnostics::throwIfAny() const {
  if (!problems_.empty()) throw InputError(problems_);
}

static std::string joinMessages(const std::vector<Problem>& ps) {
  std::string s;
  for (const auto& p : ps) {
    if (!s.empty()) s += "\n";
    s += p.format();
  }
  return s;
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(joinMessages(problems)), problems_(std::move(problems)) {}

bool reportException(Diagnostics& diag, const std::string& pointer, const std::string& context,
                     const std::exception& error, RuntimeErrors runtime) {
  const std::string prefix = context.empty() ? std::string() : context + ": ";
  if (const auto* input = dynamic_cast<const InputError*>(&error)) {
    // Already the user's words and places: only moved under the component's pointer.
    for (const auto& p : input->problems()) diag.error(pointer + p.pointer, p.message);
  } else if (const auto* param = dynamic_cast<const ParamError*>(&error)) {
    diag.error(pointer + param->pointer(), prefix + param->what());
  } else if (dynamic_cast<const std::invalid_argument*>(&error) != nullptr ||
             (runtime == RuntimeErrors::AsInput && dynamic_cast<const std::runtime_error*>(&error) != nullptr)) {
    diag.error(pointer, prefix + error.what());
  } else {
    return false;
  }
  return true;
}

int reportFatal(const std::exception& error) {
  if (const auto* input = dynamic_cast<const InputError*>(&error)) {
    for (const auto& p : input->problems()) std::fprintf(stderr, "%s\n", p.format().c_str());
    return exit_status::badInput;
  }
  if (dynamic_cast<const BlowUpError*>(&error) != nullptr) {
    // One "error: " per line, as the problems of bad input are printed.
    const std::string what = error.what();
    for (std::size_t at = 0; at <= what.size();) {
      const std::size_t end = std::min(what.find('\n', at), what.size());
      std::fprintf(stderr, "error: %s\n", what.substr(at, end - at).c_str());
      at = end + 1;
    }
    return exit_status::blowUp;
  }
  std::fprintf(stderr, "error: %s\n", error.what());
  return exit_status::runError;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<std::string> nearestNames(const std::string& word, const std::vector<std::string>& candidates,
                                      std::size_t count) {
  // A typo changes a few characters; allow more for long names.
  const std::size_t limit = word.size() <= 3 ? 1 : std::max<std::size_t>(2, word.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) {
    std::size_t d = editDistance(word, c);
    // A name that contains the word (or vice versa) is a likely match too ("Newton").
    std::string lw = word, lc = c;
    std::transform(lw.begin(), lw.end(), lw.begin(), [](unsigned char ch) { return std::tolower(ch); });
    std::transform(lc.begin(), lc.end(), lc.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (lw.size() >= 4 && lc.find(lw) != std::string::npos) d = std::min(d, limit);
    // ...and an abbreviation the user spelt out ("position" for "pos").
    if (lc.size() >= 3 && lw.rfind(lc, 0) == 0) d = std::min(d, limit);
    if (d <= limit) scored.emplace_back(d, c);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& [d, c] : scored) {
    if (out.size() == count) break;
    out.push_back(c);
  }
  return out;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const auto near = nearestNames(word, candidates);
  if (near.empty()) return "";
  std::string s = " did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i != 0) s += i + 1 == near.size() ? " or " : ", ";
    s += "'" + near[i] + "'";
  }
  return s + "?";
}

std::string joinNames(const std::vector<std::string>& names, const std::string& sep) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += sep;
    s += n;
  }
  return s;
}

std::string unknownNameMessage(const std::string& what, const std::string& name, const std::string& context,
                               const std::vector<std::string>& valid, const std::string& listLabel,
                               const std::string& emptyList) {
  return unknownNameMessage(what, name, context, valid, valid, listLabel, emptyList);
}

std::string unknownNameMessage(const std::string& what, const std::string& name, const std::string& context,
                               const std::vector<std::string>& suggested, const std::vector<std::string>& listed,
                               const std::string& listLabel, const std::string& emptyList) {
  std::string msg = what + " '" + name + "'" + context;
  const std::string hint = didYouMean(name, suggested);
  if (!hint.empty()) msg += ";" + hint;
  if (listed.empty()) {
    if (!emptyList.empty()) msg += " " + emptyList;
  } else {
    msg += " (" + listLabel + ": " + joinNames(listed) + ")";
  }
  return msg;
}

std::string pointerEscape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

}  // namespace sudodem
