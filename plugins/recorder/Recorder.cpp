// SPDX-License-Identifier: GPL-3.0-or-later
#include "Recorder.hpp"

#include "sudodem/Suggest.hpp"

#include "sudodem/ParamError.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sudodem {

namespace {

constexpr const char* kAcceptedForms =
    "iter, time, count(bodies), count(contacts), body[i].<pos|vel|angVel|force|torque|inertia>[.x|.y|.z], "
    "body[i].ori[.w|.x|.y|.z], body[i].mass, contact(i,j).<normal|fn|fs|point>[.x|.y|.z], contact(i,j).depth, "
    "<engineLabel>.<attribute>";

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A tiny scanner over one column specification.
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}
  void skipSpaces() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skipSpaces();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  /// A run of letters (an attribute or component name); empty if there is none.
  std::string_view word() {
    skipSpaces();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    return s_.substr(start, i_ - start);
  }
  /// A non-negative decimal integer that fits a body id.
  bool index(BodyId& out) {
    skipSpaces();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (i_ == start) return false;
    long long v = 0;
    auto r = std::from_chars(s_.data() + start, s_.data() + i_, v);
    if (r.ec != std::errc() || v > std::numeric_limits<BodyId>::max()) return false;
    out = static_cast<BodyId>(v);
    return true;
  }
  bool atEnd() {
    skipSpaces();
    return i_ == s_.size();
  }
  std::string_view rest() const { return s_.substr(i_); }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

/// Whether `s` is `keyword` followed (after optional spaces) by `open`.
bool startsForm(std::string_view s, std::string_view keyword, char open) {
  if (s.substr(0, keyword.size()) != keyword) return false;
  std::size_t i = keyword.size();
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return i < s.size() && s[i] == open;
}

int vectorComponent(std::string_view c) {
  if (c == "x") return 0;
  if (c == "y") return 1;
  if (c == "z") return 2;
  return -1;
}

int quaternionComponent(std::string_view c) {
  if (c == "w") return 0;
  if (c == "x") return 1;
  if (c == "y") return 2;
  if (c == "z") return 3;
  return -1;
}

/// One problem with the parameters: where (relative to the engine) and what, both as shown
/// alone and as shown in a list of several.
struct Problem {
  std::string pointer;
  std::string alone;
  std::string inList;
};

Problem columnProblem(std::size_t index, const std::string& spec, const std::string& msg) {
  return {"/columns/" + std::to_string(index), "column '" + spec + "': " + msg,
          "columns[" + std::to_string(index) + "] '" + spec + "': " + msg};
}

/// Throws a ParamError for all problems at once: at the problem's own pointer when there is
/// one, else at the deepest pointer they share.
[[noreturn]] void throwProblems(const std::vector<Problem>& ps, const std::string& suffix) {
  if (ps.size() == 1) throw ParamError(ps[0].pointer, ps[0].alone + suffix);
  std::string common = ps[0].pointer, what;
  for (const auto& p : ps) {
    while (!common.empty() && p.pointer != common && p.pointer.rfind(common + "/", 0) != 0) {
      common.erase(common.rfind('/'));
    }
    if (!what.empty()) what += "; ";
    what += p.inList;
  }
  throw ParamError(common, what + suffix);
}

void appendInteger(std::string& out, long long v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

void Recorder::declare(Declaration<Recorder>& d) {
  d.string("file", &Recorder::file_, "",
           "the data file to write; a relative path resolves under the output directory (--out); missing parent "
           "directories are created")
      .required();
  d.string("header", &Recorder::header_, "",
           "written verbatim as the first line of the file when not empty (e.g. \"iter, x, y, z\")");
  d.strings("columns", &Recorder::specs_, {},
            std::string("what each row holds, in order; accepted: ") + kAcceptedForms +
                " (a whole vector expands to 3 values, an orientation to 4)")
      .required();
  d.string("separator", &Recorder::separator_, " ", "text written between two values of a row");
  d.integer("precision", &Recorder::precision_, 0,
            "significant digits of real numbers; 0 writes the shortest text that reads back as the same double")
      .range(0, 17);
  d.boolean("append", &Recorder::append_, false,
            "append to an existing file instead of truncating it (the header is written only if the file is empty)");
  d.attribute("rows", &Recorder::rows_, "rows written so far");
}

Recorder::Recorder() = default;

void Recorder::configure() {
  columns_.clear();
  std::vector<Problem> problems;
  if (trim(file_).empty()) problems.push_back({"/file", "'file' must name a file", "'file' must name a file"});
  if (separator_.empty()) {
    const std::string m = "'separator' must not be empty (use \" \", \",\" or \"\\t\")";
    problems.push_back({"/separator", m, m});
  }
  if (specs_.empty()) {
    problems.push_back(
        {"/columns", "'columns' must name at least one column", "'columns' must name at least one column"});
  }
  bool badColumn = false;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const std::string msg = parseColumn(specs_[i], i);
    if (!msg.empty()) {
      problems.push_back(columnProblem(i, specs_[i], msg));
      badColumn = true;
    }
  }
  if (!problems.empty()) {
    throwProblems(problems, badColumn ? std::string(" (accepted columns: ") + kAcceptedForms + ")" : std::string());
  }
}

Recorder::~Recorder() = default;

std::string Recorder::parseColumn(const std::string& text, std::size_t index) {
  const std::string_view s = trim(text);
  Column col;
  col.spec = index;
  if (s.empty()) return "a column must not be empty";
  if (s == "iter" || s == "time") {
    col.source = s == "iter" ? Source::Iter : Source::Time;
    columns_.push_back(col);
    return "";
  }

  if (startsForm(s, "count", '(')) {
    Scanner sc(s.substr(5));
    sc.eat('(');
    const std::string_view what = sc.word();
    if (!sc.eat(')') || !sc.atEnd() || (what != "bodies" && what != "contacts")) {
      return "count(...) takes 'bodies' or 'contacts': write count(bodies) or count(contacts)";
    }
    col.source = what == "bodies" ? Source::CountBodies : Source::CountContacts;
    columns_.push_back(col);
    return "";
  }

  if (startsForm(s, "body", '[')) {
    Scanner sc(s.substr(4));
    sc.eat('[');
    if (!sc.index(col.a)) return "the body index must be a non-negative integer, as in body[0].pos.x";
    if (!sc.eat(']')) return "expected ']' after the body index, as in body[0].pos.x";
    if (!sc.eat('.')) return "expected '.<attribute>' after body[i], as in body[0].pos.x";
    const std::string_view attr = sc.word();
    static const std::vector<std::string> names = {"pos", "vel", "angVel", "ori", "mass", "inertia", "force", "torque"};
    std::vector<Vector3r> BodyStore::*vec = nullptr;
    if (attr == "pos")
      vec = &BodyStore::pos;
    else if (attr == "vel")
      vec = &BodyStore::vel;
    else if (attr == "angVel")
      vec = &BodyStore::angVel;
    else if (attr == "inertia")
      vec = &BodyStore::inertia;
    else if (attr == "force")
      vec = &BodyStore::force;
    else if (attr == "torque")
      vec = &BodyStore::torque;
    else if (attr != "ori" && attr != "mass") {
      return unknownNameMessage("unknown body attribute", std::string(attr), "", names, "body attributes");
    }
    std::string_view comp;
    if (sc.eat('.')) {
      comp = sc.word();
      if (comp.empty()) return "expected a component name after '" + std::string(attr) + ".'";
    }
    if (!sc.atEnd()) return "unexpected '" + std::string(sc.rest()) + "' at the end";
    if (attr == "mass") {
      if (!comp.empty()) return "mass is a number, not a vector: write body[i].mass";
      col.source = Source::BodyMass;
      columns_.push_back(col);
      return "";
    }
    if (attr == "ori") {
      col.source = Source::BodyOri;
      if (comp.empty()) {
        for (std::uint8_t k = 0; k < 4; ++k) {
          col.component = k;
          columns_.push_back(col);
        }
        return "";
      }
      const int k = quaternionComponent(comp);
      if (k < 0)
        return "'" + std::string(comp) + "' is not a component of ori (use .w, .x, .y, .z, or none for all four)";
      col.component = static_cast<std::uint8_t>(k);
      columns_.push_back(col);
      return "";
    }
    col.source = Source::BodyVector;
    col.vector = vec;
    if (comp.empty()) {
      for (std::uint8_t k = 0; k < 3; ++k) {
        col.component = k;
        columns_.push_back(col);
      }
      return "";
    }
    const int k = vectorComponent(comp);
    if (k < 0) {
      return "'" + std::string(comp) + "' is not a component of " + std::string(attr) +
             " (use .x, .y, .z, or none for all three)";
    }
    col.component = static_cast<std::uint8_t>(k);
    columns_.push_back(col);
    return "";
  }

  if (startsForm(s, "contact", '(')) {
    Scanner sc(s.substr(7));
    sc.eat('(');
    if (!sc.index(col.a)) return "the first body index must be a non-negative integer, as in contact(0,1).fn.z";
    if (!sc.eat(',')) return "expected ',' and the second body index, as in contact(0,1).fn.z";
    if (!sc.index(col.b)) return "the second body index must be a non-negative integer, as in contact(0,1).fn.z";
    if (!sc.eat(')')) return "expected ')' after the two body indices, as in contact(0,1).fn.z";
    if (col.a == col.b) return "a contact is between two different bodies";
    if (!sc.eat('.')) return "expected '.<attribute>' after contact(i,j), as in contact(0,1).fn.z";
    const std::string_view attr = sc.word();
    static const std::vector<std::string> names = {"depth", "normal", "point", "fn", "fs"};
    if (attr == "normal")
      col.field = ContactField::Normal;
    else if (attr == "point")
      col.field = ContactField::Point;
    else if (attr == "fn")
      col.field = ContactField::NormalForce;
    else if (attr == "fs")
      col.field = ContactField::ShearForce;
    else if (attr != "depth") {
      return unknownNameMessage("unknown contact attribute", std::string(attr), "", names, "contact attributes");
    }
    std::string_view comp;
    if (sc.eat('.')) {
      comp = sc.word();
      if (comp.empty()) return "expected a component name after '" + std::string(attr) + ".'";
    }
    if (!sc.atEnd()) return "unexpected '" + std::string(sc.rest()) + "' at the end";
    if (attr == "depth") {
      if (!comp.empty()) return "depth is a number, not a vector: write contact(i,j).depth";
      col.source = Source::ContactDepth;
      columns_.push_back(col);
      return "";
    }
    col.source = Source::ContactVector;
    if (comp.empty()) {
      for (std::uint8_t k = 0; k < 3; ++k) {
        col.component = k;
        columns_.push_back(col);
      }
      return "";
    }
    const int k = vectorComponent(comp);
    if (k < 0) {
      return "'" + std::string(comp) + "' is not a component of " + std::string(attr) +
             " (use .x, .y, .z, or none for all three)";
    }
    col.component = static_cast<std::uint8_t>(k);
    columns_.push_back(col);
    return "";
  }

  // <engineLabel>.<attribute>; resolved in setup(), when every engine exists.
  const auto dot = s.find('.');
  const bool brackets = s.find_first_of("[]()") != std::string_view::npos;
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == s.size() || brackets) {
    static const std::vector<std::string> simple = {"iter", "time", "count(bodies)", "count(contacts)"};
    std::string m = "not a column I know;" + didYouMean(std::string(s), simple);
    if (m.back() == ';') m.pop_back();
    return m;
  }
  col.source = Source::EngineAttribute;
  columns_.push_back(col);
  return "";
}

void Recorder::setup(Scene& scene) {
  out_.close();
  rows_ = resumeBytes_ >= 0 ? rows_ : 0;  // a resumed recorder counts on

  // Check everything the scene decides before touching the file, so a bad scene does not
  // truncate the data of an earlier run.
  std::vector<Problem> problems;
  const auto nBodies = static_cast<long long>(scene.bodies.size());
  std::size_t lastReported = static_cast<std::size_t>(-1);
  auto report = [&](const Column& c, const std::string& msg) {
    if (c.spec == lastReported) return;  // a whole vector is several columns of one entry
    lastReported = c.spec;
    problems.push_back(columnProblem(c.spec, specs_[c.spec], msg));
  };
  auto bodyRange = [&](BodyId id) {
    return "body index " + std::to_string(id) + " is out of range (the scene has " + std::to_string(nBodies) +
           " bodies" + (nBodies > 0 ? ", 0.." + std::to_string(nBodies - 1) : std::string()) + ")";
  };
  std::vector<std::string> labels;
  for (const auto& e : scene.engines) {
    if (!e->label.empty()) labels.push_back(e->label);
  }
  for (auto& c : columns_) {
    switch (c.source) {
      case Source::BodyVector:
      case Source::BodyOri:
      case Source::BodyMass:
        if (c.a >= nBodies) report(c, bodyRange(c.a));
        break;
      case Source::ContactDepth:
      case Source::ContactVector:
        if (c.a >= nBodies)
          report(c, bodyRange(c.a));
        else if (c.b >= nBodies)
          report(c, bodyRange(c.b));
        break;
      case Source::EngineAttribute: {
        const std::string spec(trim(specs_[c.spec]));
        c.engine = nullptr;
        // A label may itself contain dots: take the first prefix that names an engine.
        for (auto dot = spec.find('.'); dot != std::string::npos; dot = spec.find('.', dot + 1)) {
          if (dot == 0) continue;
          if (const Engine* e = scene.findEngine(spec.substr(0, dot))) {
            c.engine = e;
            c.attribute = spec.substr(dot + 1);
            break;
          }
        }
        if (c.engine == nullptr) {
          const std::string wanted = spec.substr(0, spec.find('.'));
          report(c, unknownNameMessage("no engine is labelled", wanted, "", labels, "engine labels",
                                       "(no engine has a label)"));
          break;
        }
        const auto names = c.engine->attributeNames();
        double probe = 0;
        if (std::find(names.begin(), names.end(), c.attribute) == names.end() &&
            !c.engine->attribute(c.attribute, probe)) {
          const std::string engine = "engine '" + c.engine->label + "' (" +
                                     (c.engine->typeName.empty() ? std::string("engine") : c.engine->typeName) + ")";
          report(c, unknownNameMessage(engine + " has no attribute", c.attribute, "", names, "attributes",
                                       "(it has no attributes)"));
        }
        break;
      }
      default:
        break;
    }
  }
  if (!problems.empty()) throwProblems(problems, "");

  path_ = OutputFile::resolve(file_, scene.outputDir);
  if (resumeBytes_ >= 0) {
    out_.resume(path_, resumeBytes_, header_);
  } else {
    out_.open(path_, append_ ? OutputFile::Mode::Append : OutputFile::Mode::Truncate, header_);
  }
  row_.reserve(columns_.size() * 24 + 1);
}

void Recorder::run(Scene& scene) {
  if (!out_.isOpen()) throw std::logic_error("Recorder::run() called before setup() (or after finish())");
  row_.clear();
  const BodyStore& b = scene.bodies;
  const auto nBodies = static_cast<BodyId>(b.size());
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (k != 0) row_ += separator_;
    const Column& c = columns_[k];
    const auto ia = static_cast<std::size_t>(c.a);
    double v = 0;
    switch (c.source) {
      case Source::Iter:
        appendInteger(row_, scene.iter);
        continue;
      case Source::CountBodies:
        appendInteger(row_, static_cast<long long>(b.size()));
        continue;
      case Source::CountContacts:
        appendInteger(row_, static_cast<long long>(std::count_if(scene.contacts.begin(), scene.contacts.end(),
                                                                 [](const Contact& x) { return x.isReal(); })));
        continue;
      case Source::Time:
        v = scene.time;
        break;
      case Source::BodyVector:
        v = c.a < nBodies ? (b.*c.vector)[ia][c.component] : kNaN;
        break;
      case Source::BodyOri:
        if (c.a >= nBodies) {
          v = kNaN;
        } else {
          const Quaternionr& q = b.ori[ia];
          v = c.component == 0 ? q.w() : c.component == 1 ? q.x() : c.component == 2 ? q.y() : q.z();
        }
        break;
      case Source::BodyMass:
        v = c.a < nBodies ? b.mass[ia] : kNaN;
        break;
      case Source::ContactDepth:
      case Source::ContactVector: {
        const Contact* ct = scene.contacts.find(c.a, c.b);
        if (ct == nullptr || !ct->isReal()) break;  // 0
        if (c.source == Source::ContactDepth) {
          v = ct->geom->penetrationDepth;
          break;
        }
        // Seen from body a: directed quantities flip when the contact stores (b, a).
        const double sign = ct->id1 == c.a ? 1.0 : -1.0;
        switch (c.field) {
          case ContactField::Normal:
            v = sign * ct->geom->normal[c.component];
            break;
          case ContactField::Point:
            v = ct->geom->contactPoint[c.component];
            break;
          case ContactField::NormalForce:
            v = sign * ct->phys->normalForce[c.component];
            break;
          case ContactField::ShearForce:
            v = sign * ct->phys->shearForce[c.component];
            break;
        }
        break;
      }
      case Source::EngineAttribute:
        if (!c.engine->attribute(c.attribute, v)) v = kNaN;
        break;
    }
    appendNumber(row_, v, precision_);
  }
  row_ += '\n';
  out_.write(row_);
  ++rows_;
}

void Recorder::finish(Scene&) { out_.close(); }

void Recorder::saveState(nlohmann::json& out) const {
  PeriodicEngine::saveState(out);
  out["rows"] = rows_;
  out["bytes"] = out_.length();
}

void Recorder::loadState(const nlohmann::json& in) {
  PeriodicEngine::loadState(in);
  rows_ = in.at("rows").get<long long>();
  resumeBytes_ = in.at("bytes").get<long long>();
  // -1 would mean "not resumed" and start the file afresh: a damaged checkpoint, not a choice.
  if (rows_ < 0 || resumeBytes_ < 0) throw std::runtime_error("state 'rows' or 'bytes' is negative");
}

void Recorder::appendNumber(std::string& out, double value, int precision) {
  if (value == 0) value = 0;  // -0 is written as 0
  char buf[64];
  const auto r = precision > 0 ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, precision)
                               : std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

}  // namespace sudodem
