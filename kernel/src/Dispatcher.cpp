// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Dispatcher.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace sudodem {

namespace {

const TypeInfo& infoOf(const Registry& r, const Component& c) { return *r.find(c.typeName); }

/// Picks, among `candidates` (functor components), the one whose dispatch types match
/// (a, b) most closely through the type lineages; ties at the best distance are ambiguous.
struct Match {
  const Component* functor = nullptr;
  bool swap = false;
  bool ambiguous = false;
  std::string other;
};

Match bestPair(const Registry& reg, const std::vector<std::shared_ptr<Component>>& candidates, const std::string& a,
               const std::string& b) {
  const auto la = reg.lineage(a), lb = reg.lineage(b);
  auto depth = [](const std::vector<std::string>& l, const std::string& t) -> int {
    auto it = std::find(l.begin(), l.end(), t);
    return it == l.end() ? -1 : static_cast<int>(it - l.begin());
  };
  Match best;
  int bestScore = 1 << 30;
  for (const auto& c : candidates) {
    const TypeInfo& t = infoOf(reg, *c);
    const std::string& ta = t.dispatchTypes.at(0);
    const std::string& tb = t.dispatchTypes.at(1);
    for (int swap = 0; swap < 2; ++swap) {
      const int da = depth(la, swap ? tb : ta), db = depth(lb, swap ? ta : tb);
      if (da < 0 || db < 0) continue;
      const int score = da + db;
      if (score < bestScore) {
        bestScore = score;
        best = Match{c.get(), swap == 1, false, ""};
      } else if (score == bestScore && best.functor != c.get()) {
        best.ambiguous = true;
        best.other = c->typeName;
      }
      if (ta == tb) break;  // symmetric functor: one orientation is enough
    }
  }
  return best;
}

}  // namespace

void Dispatcher::build(const Registry& reg, ComponentFactory& factory, Scene& scene, Functors listed,
                       const Where& where) {
  Diagnostics& diag = factory.diagnostics();
  const auto& bodies = scene.bodies;
  const auto shapeTypes = reg.namesOfKind(Kind::Shape);
  nShapes_ = static_cast<int>(shapeTypes.size());
  nMaterials_ = static_cast<int>(scene.materials.size());
  shapeNames_ = shapeTypes;

  // Which shape types are present, and which pairs can meet (at least one body not fixed).
  std::vector<char> present(static_cast<std::size_t>(nShapes_), 0), movable(static_cast<std::size_t>(nShapes_), 0);
  std::vector<std::size_t> count(static_cast<std::size_t>(nShapes_), 0);
  std::vector<std::set<int>> materialsOfShape(static_cast<std::size_t>(nShapes_));
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto s = static_cast<std::size_t>(bodies.shapeType[i]);
    present[s] = 1;
    ++count[s];
    if (!bodies.isFixed(static_cast<BodyId>(i))) movable[s] = 1;
    materialsOfShape[s].insert(bodies.material[i]);
  }

  auto autoPick = [&](Kind kind, std::vector<std::shared_ptr<Component>>& list, const std::string& ptr, auto&& needed) {
    if (!list.empty()) return;
    for (const TypeInfo* t : reg.ofKind(kind)) {
      if (!needed(*t)) continue;
      bool complete = true;
      for (const auto& p : t->schema.params()) {
        if (p.required) {
          diag.error(ptr, t->name + " would be picked automatically, but its parameter '" + p.name +
                              "' has no default: list it here with a value");
          complete = false;
        }
      }
      if (!complete) continue;
      // The defaults are the plugin's, not the scene's: their problems point at the list.
      const std::size_t before = diag.problems().size();
      auto c = factory.build(kind, nlohmann::json{{"type", t->name}}, ptr);
      for (const auto& p : t->schema.params()) diag.repoint(before, ptr + "/" + pointerEscape(p.name), ptr);
      if (c)
        list.push_back(c);
      else
        diag.error(ptr, t->name +
                            " would be picked automatically, but its defaults are refused: list it here with "
                            "valid values");
    }
  };
  auto isPresentShape = [&](const std::string& name) {
    for (std::size_t s = 0; s < shapeTypes.size(); ++s) {
      if (!present[s]) continue;
      const auto lin = reg.lineage(shapeTypes[s]);
      if (std::find(lin.begin(), lin.end(), name) != lin.end()) return true;
    }
    return false;
  };
  std::set<std::string> presentMaterialTypes;
  for (const auto& m : scene.materials) {
    for (const auto& l : reg.lineage(m->typeName)) presentMaterialTypes.insert(l);
  }
  const bool autoBound = listed.bound.empty(), autoGeom = listed.geom.empty(), autoPhys = listed.phys.empty(),
             autoLaw = listed.law.empty();
  autoPick(Kind::BoundFunctor, listed.bound, where.bound,
           [&](const TypeInfo& t) { return isPresentShape(t.dispatchTypes[0]); });
  autoPick(Kind::GeomFunctor, listed.geom, where.geom,
           [&](const TypeInfo& t) { return isPresentShape(t.dispatchTypes[0]) && isPresentShape(t.dispatchTypes[1]); });
  autoPick(Kind::PhysFunctor, listed.phys, where.phys, [&](const TypeInfo& t) {
    return presentMaterialTypes.count(t.dispatchTypes[0]) && presentMaterialTypes.count(t.dispatchTypes[1]);
  });
  // Laws are picked below, once the geometry and physics types in use are known.

  // Bo1 table.
  scene.boundFunctors.assign(static_cast<std::size_t>(nShapes_), nullptr);
  for (int s = 0; s < nShapes_; ++s) {
    if (!present[static_cast<std::size_t>(s)]) continue;
    const auto lin = reg.lineage(shapeTypes[static_cast<std::size_t>(s)]);
    const Component* best = nullptr;
    std::size_t bestDepth = lin.size();
    for (const auto& c : listed.bound) {
      const auto& t = infoOf(reg, *c);
      auto it = std::find(lin.begin(), lin.end(), t.dispatchTypes[0]);
      if (it != lin.end() && static_cast<std::size_t>(it - lin.begin()) < bestDepth) {
        bestDepth = static_cast<std::size_t>(it - lin.begin());
        best = c.get();
      }
    }
    if (best == nullptr) {
      auto names = reg.namesOfKind(Kind::BoundFunctor);
      diag.error(where.bound, "no bound functor (Bo1) for shape " + shapeTypes[static_cast<std::size_t>(s)] +
                                  (autoBound ? " among the registered ones (" : " in the list given (registered: ") +
                                  joinNames(names) + ")");
      continue;
    }
    scene.boundFunctors[static_cast<std::size_t>(s)] = static_cast<const BoundFunctor*>(best);
    report_.push_back("Bo1  " + shapeTypes[static_cast<std::size_t>(s)] + " -> " + best->typeName);
  }

  // Ig2 table.
  geom_.assign(static_cast<std::size_t>(nShapes_ * nShapes_), GeomSlot{});
  std::map<const Component*, int> geomIndex;
  std::vector<std::pair<int, int>> geomPairs;  // (shape a, shape b) that can occur, a <= b
  for (int a = 0; a < nShapes_; ++a) {
    for (int b = a; b < nShapes_; ++b) {
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      if (!present[ua] || !present[ub]) continue;
      // A shape type meets itself only if there are two bodies of it.
      const bool canMeet =
          a == b ? (movable[ua] && count[ua] >= 2) : ((movable[ua] && present[ub]) || (movable[ub] && present[ua]));
      if (!canMeet) continue;
      const auto& na = shapeTypes[ua];
      const auto& nb = shapeTypes[ub];
      Match m = bestPair(reg, listed.geom, na, nb);
      if (m.functor == nullptr) {
        auto names = reg.namesOfKind(Kind::GeomFunctor);
        diag.error(where.geom, "no geometry functor (Ig2) for the shape pair (" + na + ", " + nb + ")" +
                                   (autoGeom ? "; registered Ig2 functors: " : " in the list given; registered: ") +
                                   joinNames(names));
        continue;
      }
      if (m.ambiguous) {
        diag.error(where.geom, "two geometry functors fit the shape pair (" + na + ", " + nb +
                                   "): " + m.functor->typeName + " and " + m.other + "; list only one of them");
        continue;
      }
      auto [it, added] = geomIndex.try_emplace(m.functor, static_cast<int>(geomUsed_.size()));
      if (added) geomUsed_.push_back({m.functor->typeName, infoOf(reg, *m.functor).produces});
      const auto* f = static_cast<const GeomFunctor*>(m.functor);
      // m.swap: the functor expects (b, a); a contact (a, b) must swap, (b, a) must not.
      geom_[ua * static_cast<std::size_t>(nShapes_) + ub] = GeomSlot{f, m.swap, it->second};
      geom_[ub * static_cast<std::size_t>(nShapes_) + ua] = GeomSlot{f, a == b ? false : !m.swap, it->second};
      report_.push_back("Ig2  (" + na + ", " + nb + ") -> " + m.functor->typeName + (m.swap ? " [swapped]" : ""));
      geomPairs.emplace_back(a, b);
    }
  }

  // Ip2 table over scene materials that can meet through some shape pair.
  phys_.assign(static_cast<std::size_t>(nMaterials_ * nMaterials_), PhysSlot{});
  std::map<const Component*, int> physIndex;
  std::set<std::pair<int, int>> materialPairs;
  for (auto [a, b] : geomPairs) {
    for (int ma : materialsOfShape[static_cast<std::size_t>(a)]) {
      for (int mb : materialsOfShape[static_cast<std::size_t>(b)])
        materialPairs.insert({std::min(ma, mb), std::max(ma, mb)});
    }
  }
  for (auto [ma, mb] : materialPairs) {
    const auto& A = *scene.materials[static_cast<std::size_t>(ma)];
    const auto& B = *scene.materials[static_cast<std::size_t>(mb)];
    Match m = bestPair(reg, listed.phys, A.typeName, B.typeName);
    const std::string pairName = "(" + A.typeName + " '" + A.label + "', " + B.typeName + " '" + B.label + "')";
    if (m.functor == nullptr) {
      auto names = reg.namesOfKind(Kind::PhysFunctor);
      diag.error(where.phys, "no physics functor (Ip2) for the material pair " + pairName +
                                 (autoPhys ? "; registered Ip2 functors: " : " in the list given; registered: ") +
                                 joinNames(names));
      continue;
    }
    if (m.ambiguous) {
      diag.error(where.phys, "two physics functors fit the material pair " + pairName + ": " + m.functor->typeName +
                                 " and " + m.other + "; list only one of them");
      continue;
    }
    auto [it, added] = physIndex.try_emplace(m.functor, static_cast<int>(physUsed_.size()));
    if (added) physUsed_.push_back({m.functor->typeName, infoOf(reg, *m.functor).produces});
    const auto* f = static_cast<const PhysFunctor*>(m.functor);
    phys_[static_cast<std::size_t>(ma * nMaterials_ + mb)] = PhysSlot{f, m.swap, it->second};
    phys_[static_cast<std::size_t>(mb * nMaterials_ + ma)] = PhysSlot{f, ma == mb ? false : !m.swap, it->second};
    report_.push_back("Ip2  " + pairName + " -> " + m.functor->typeName);
  }

  // Law table over (geometry type, physics type) combinations in use.
  nPhys_ = static_cast<int>(physUsed_.size());
  law_.assign(geomUsed_.size() * physUsed_.size(), nullptr);
  std::set<std::pair<std::string, std::string>> lawPairs;
  for (const auto& g : geomUsed_) {
    for (const auto& p : physUsed_) lawPairs.insert({g.producedType, p.producedType});
  }
  if (autoLaw) {
    autoPick(Kind::LawFunctor, listed.law, where.law, [&](const TypeInfo& t) {
      for (const auto& [g, p] : lawPairs) {
        const auto lg = reg.lineage(g), lp = reg.lineage(p);
        if (std::find(lg.begin(), lg.end(), t.dispatchTypes[0]) != lg.end() &&
            std::find(lp.begin(), lp.end(), t.dispatchTypes[1]) != lp.end()) {
          return true;
        }
      }
      return false;
    });
  }
  for (std::size_t gi = 0; gi < geomUsed_.size(); ++gi) {
    for (std::size_t pi = 0; pi < physUsed_.size(); ++pi) {
      const auto& g = geomUsed_[gi].producedType;
      const auto& p = physUsed_[pi].producedType;
      // Laws are not symmetric: (geometry, physics) only.
      const auto lg = reg.lineage(g), lp = reg.lineage(p);
      const Component* best = nullptr;
      std::string other;
      int bestScore = 1 << 30;
      bool ambiguous = false;
      for (const auto& c : listed.law) {
        const auto& t = infoOf(reg, *c);
        auto ig = std::find(lg.begin(), lg.end(), t.dispatchTypes[0]);
        auto ip = std::find(lp.begin(), lp.end(), t.dispatchTypes[1]);
        if (ig == lg.end() || ip == lp.end()) continue;
        const int score = static_cast<int>((ig - lg.begin()) + (ip - lp.begin()));
        if (score < bestScore) {
          bestScore = score;
          best = c.get();
          ambiguous = false;
        } else if (score == bestScore) {
          ambiguous = true;
          other = c->typeName;
        }
      }
      if (best == nullptr) {
        auto names = reg.namesOfKind(Kind::LawFunctor);
        diag.error(where.law, "no contact law for geometry " + g + " (from " + geomUsed_[gi].functorName +
                                  ") with physics " + p + " (from " + physUsed_[pi].functorName + ")" +
                                  (autoLaw ? "; registered laws: " : " in the list given; registered: ") +
                                  joinNames(names));
        continue;
      }
      if (ambiguous) {
        diag.error(where.law, "two laws fit (" + g + ", " + p + "): " + best->typeName + " and " + other +
                                  "; list only one of them");
        continue;
      }
      law_[gi * physUsed_.size() + pi] = static_cast<const LawFunctor*>(best);
      const std::string line = "Law  (" + g + ", " + p + ") -> " + best->typeName;
      if (std::find(report_.begin(), report_.end(), line) == report_.end()) report_.push_back(line);
    }
  }
  functors_ = std::move(listed);
}

std::string Dispatcher::describe(const Scene&) const {
  std::string s;
  for (const auto& line : report_) s += line + "\n";
  return s;
}

}  // namespace sudodem
