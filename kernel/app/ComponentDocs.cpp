// SPDX-License-Identifier: GPL-3.0-or-later
#include "ComponentDocs.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "sudodem/kernel/AtomicFile.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace sudodem {

namespace {

constexpr const char* kBeginPage = "<!-- BEGIN GENERATED: parameters (sudodem-run --component-docs) -->";
constexpr const char* kBeginIndex = "<!-- BEGIN GENERATED: index (sudodem-run --component-docs) -->";
constexpr const char* kBeginPrefix = "<!-- BEGIN GENERATED:";
constexpr const char* kEnd = "<!-- END GENERATED -->";
constexpr const char* kIndexFile = "README.md";

/// Shortest text that reads back as the same double, with a bare exponent (1e9, 1e-10)
/// as scene files write them, so a page shows the value the way a user types it.
std::string number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, r.ptr);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e), exp = s.substr(e + 1);
  const bool neg = !exp.empty() && exp[0] == '-';
  if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) exp.erase(0, 1);
  exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
  return mant + "e" + (neg ? "-" : "") + exp;
}

/// JSON text with the numbers written by number(); nlohmann's dump would print 1e9 as
/// 1000000000.0.
std::string value(const json& v) {
  if (v.is_number_float()) return number(v.get<double>());
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + value(v[i]);
    return s + "]";
  }
  if (v.is_object()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [k, x] : v.items()) {
      s += (first ? "" : ", ") + json(k).dump() + ": " + value(x);
      first = false;
    }
    return s + "}";
  }
  return v.dump();
}

/// Table cells are one line and a '|' would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string range(const ParamSpec& p) {
  if (p.min && p.max) return std::string(p.minExclusive ? "(" : "[") + number(*p.min) + ", " + number(*p.max) + "]";
  if (p.min) return std::string(p.minExclusive ? "> " : "≥ ") + number(*p.min);
  if (p.max) return "≤ " + number(*p.max);
  return "";
}

std::string typeName(const ParamSpec& p) {
  std::string s = paramTypeName(p.type);
  if (p.type == ParamType::Component || p.type == ParamType::ComponentList)
    s += std::string(" (") + kindName(p.componentKind) + ")";
  return s;
}

std::string defaultText(const ParamSpec& p) {
  if (p.required) return "required";
  if (p.defaultValue.is_null()) return "none";
  return code(value(p.defaultValue));
}

std::string choicesText(const ParamSpec& p) {
  std::string s;
  for (std::size_t i = 0; i < p.choices.size(); ++i) s += (i ? ", " : "") + code(p.choices[i]);
  return s;
}

std::string pluginText(const std::string& plugin) {
  if (plugin == "core") return "`core` (the kernel, `libsudodem_core.so`)";
  return code(plugin) + " (`libsudodem_" + plugin + ".so`)";
}

std::string codeList(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + code(names[i]);
  return s;
}

/// Up to the first full stop followed by a space, so "e.g. 1.5" inside does not cut it.
std::string firstSentence(const std::string& doc) {
  const auto dot = doc.find(". ");
  return dot == std::string::npos ? doc : doc.substr(0, dot + 1);
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where the generated block of a page lies: [begin, end) including the END line and its
/// newline; npos when the page has no complete block.
std::pair<std::size_t, std::size_t> blockSpan(const std::string& text) {
  const auto b = text.find(kBeginPrefix);
  if (b == std::string::npos) return {std::string::npos, std::string::npos};
  auto e = text.find(kEnd, b);
  if (e == std::string::npos) return {std::string::npos, std::string::npos};
  e += std::string(kEnd).size();
  if (e < text.size() && text[e] == '\n') ++e;
  return {b, e};
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// A unified-diff-like excerpt (one line of context, "..." between hunks): the blocks are
/// a few dozen lines, so a plain LCS table is cheap.
std::string diff(const std::string& oldText, const std::string& newText) {
  const auto a = lines(oldText), b = lines(newText);
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> lcs(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::vector<std::pair<char, std::string>> ops;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      ops.emplace_back(' ', a[i++]);
      ++j;
    } else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) {
      ops.emplace_back('-', a[i++]);
    } else {
      ops.emplace_back('+', b[j++]);
    }
  }
  std::vector<bool> shown(ops.size(), false);
  for (std::size_t k = 0; k < ops.size(); ++k) {
    if (ops[k].first == ' ') continue;
    for (std::size_t c = (k == 0 ? 0 : k - 1); c <= std::min(k + 1, ops.size() - 1); ++c) shown[c] = true;
  }
  std::string out = "    --- page\n    +++ registry\n";
  bool gap = false;
  for (std::size_t k = 0; k < ops.size(); ++k) {
    if (!shown[k]) {
      gap = true;
      continue;
    }
    if (gap) out += "    ...\n";
    gap = false;
    out += std::string("    ") + ops[k].first + ops[k].second + "\n";
  }
  return out;
}

}  // namespace

std::string ComponentDocs::typeBlock(const TypeInfo& t) const {
  std::ostringstream o;
  o << kBeginPage << "\n## Parameters\n\n";
  o << "Kind: " << code(kindName(t.kind)) << ". Plugin: " << pluginText(t.plugin) << ".\n";
  if (!t.dispatchTypes.empty()) {
    o << "Dispatch: " << codeList(t.dispatchTypes);
    if (!t.produces.empty()) o << " → " << code(t.produces);
    o << ".\n";
  }
  if (!t.bases.empty()) o << "Stands in for: " << codeList(t.bases) << ".\n";
  o << "\nRegistered description: " << t.doc << "\n\n";

  const auto& params = t.schema.params();
  if (params.empty()) {
    o << "No parameters.\n\n" << kEnd << "\n";
    return o.str();
  }
  // Range, units and choices are empty for most types; a column only when a row uses it.
  const bool hasRange = std::any_of(params.begin(), params.end(), [](const auto& p) { return p.min || p.max; });
  const bool hasUnits = std::any_of(params.begin(), params.end(), [](const auto& p) { return !p.units.empty(); });
  const bool hasChoices = std::any_of(params.begin(), params.end(), [](const auto& p) { return !p.choices.empty(); });
  o << "| Name | Type | Default" << (hasRange ? " | Range" : "") << (hasUnits ? " | Units" : "")
    << (hasChoices ? " | Choices" : "") << " | Description |\n";
  o << "|------|------|---------" << (hasRange ? "|-------" : "") << (hasUnits ? "|-------" : "")
    << (hasChoices ? "|---------" : "") << "|-------------|\n";
  for (const auto& p : params) {
    o << "| " << code(p.name) << " | " << cell(typeName(p)) << " | " << cell(defaultText(p));
    if (hasRange) o << " | " << range(p);
    if (hasUnits) o << " | " << cell(p.units);
    if (hasChoices) o << " | " << cell(choicesText(p));
    o << " | " << (p.ignored ? "**ignored** (accepted for SudoDEM compatibility, no effect): " : "") << cell(p.doc)
      << " |\n";
  }
  if (!t.attributes.empty()) {
    o << "\nRead-only attributes (`<label>.<name>` in a Recorder column; the numeric parameters are readable "
         "too):\n\n| Name | Description |\n|------|-------------|\n";
    for (const auto& [name, doc] : t.attributes) o << "| " << code(name) << " | " << cell(doc) << " |\n";
  }
  o << "\n" << kEnd << "\n";
  return o.str();
}

std::string ComponentDocs::indexBlock() const {
  std::vector<const TypeInfo*> types;
  for (const auto& [name, t] : registry_.all()) types.push_back(&t);
  std::stable_sort(types.begin(), types.end(), [](const TypeInfo* a, const TypeInfo* b) {
    return static_cast<int>(a->kind) < static_cast<int>(b->kind);
  });
  std::ostringstream o;
  o << kBeginIndex << "\n| Kind | Type | Plugin | Description |\n|------|------|--------|-------------|\n";
  for (const TypeInfo* t : types) {
    o << "| " << kindName(t->kind) << " | [" << code(t->name) << "](" << t->name << ".md) | "
      << (t->plugin == "core" ? "core (the kernel)" : t->plugin) << " | " << cell(firstSentence(t->doc)) << " |\n";
  }
  o << kEnd << "\n";
  return o.str();
}

std::vector<std::pair<std::string, std::string>> ComponentDocs::expectedBlocks() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, t] : registry_.all()) out.emplace_back(name + ".md", typeBlock(t));
  out.emplace_back(kIndexFile, indexBlock());
  return out;
}

std::vector<std::string> ComponentDocs::update(const fs::path& dir) const {
  fs::create_directories(dir);
  std::vector<std::string> changed;
  for (const auto& [file, block] : expectedBlocks()) {
    const fs::path path = dir / file;
    std::string text;
    if (fs::exists(path)) {
      text = readFile(path);
      const auto [b, e] = blockSpan(text);
      const std::string updated = b == std::string::npos
                                      ? text + (text.empty() || text.back() == '\n' ? "\n" : "\n\n") + block
                                      : text.substr(0, b) + block + text.substr(e);
      if (updated == text) continue;
      text = updated;
    } else {
      const TypeInfo* t = registry_.find(file.substr(0, file.size() - 3));
      const std::string title = t == nullptr ? "Component reference" : t->name + " (" + kindName(t->kind) + ")";
      text = "# " + title + "\n\n" + block;
    }
    writeFileAtomically(path, text);
    changed.push_back(file);
  }
  return changed;
}

std::vector<std::string> ComponentDocs::check(const fs::path& dir) const {
  std::vector<std::string> problems;
  std::set<std::string> expected;
  for (const auto& [file, block] : expectedBlocks()) {
    expected.insert(file);
    const fs::path path = dir / file;
    if (!fs::exists(path)) {
      problems.push_back(file + ": missing (a registered type without a page)");
      continue;
    }
    const std::string text = readFile(path);
    const auto [b, e] = blockSpan(text);
    if (b == std::string::npos) {
      problems.push_back(file + ": no generated block (" + kBeginPrefix + " ... " + kEnd + ")");
    } else if (text.compare(b, e - b, block) != 0) {
      problems.push_back(file + ": the generated block differs from the registry\n" +
                         diff(text.substr(b, e - b), block));
    }
  }
  std::vector<std::string> stray;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (entry.path().extension() == ".md" && !expected.count(f)) stray.push_back(f);
  }
  std::sort(stray.begin(), stray.end());
  for (const auto& f : stray) problems.push_back(f + ": no registered type of this name");
  return problems;
}

}  // namespace sudodem
