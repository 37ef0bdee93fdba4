// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Dispatcher.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace sudodem {

namespace {

const TypeInfo& infoOf(const Registry& r, const Component& c) { return *r.find(c.typeName); }

int depthIn(const std::vector<std::string>& lineage, const std::string& t) {
  auto it = std::find(lineage.begin(), lineage.end(), t);
  return it == lineage.end() ? -1 : static_cast<int>(it - lineage.begin());
}

/// A functor that may fill a table slot: one listed in the scene, or a registered type
/// that is built (with its defaults) only once it is picked.
struct Candidate {
  const TypeInfo* info = nullptr;
  std::shared_ptr<Component> built;
};

/// How closely candidate `index` fits a pair: the sum of the two lineage distances.
struct Fit {
  int index = -1;
  int score = 0;
  bool swap = false;
};

std::vector<Candidate> candidatesFor(const Registry& reg, Kind kind,
                                     const std::vector<std::shared_ptr<Component>>& list) {
  std::vector<Candidate> out;
  if (!list.empty()) {
    for (const auto& c : list) out.push_back({&infoOf(reg, *c), c});
  } else {
    for (const TypeInfo* t : reg.ofKind(kind)) out.push_back({t, nullptr});
  }
  return out;
}

/// Every candidate whose two dispatch types are in the lineages of (a, b), either way
/// round; the nearer orientation counts.
std::vector<Fit> pairFits(const Registry& reg, const std::vector<Candidate>& cands, const std::string& a,
                          const std::string& b) {
  const auto la = reg.lineage(a), lb = reg.lineage(b);
  std::vector<Fit> out;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const auto& d = cands[i].info->dispatchTypes;
    Fit best{-1, 0, false};
    for (int swap = 0; swap < 2; ++swap) {
      const int da = depthIn(la, swap ? d.at(1) : d.at(0)), db = depthIn(lb, swap ? d.at(0) : d.at(1));
      if (da >= 0 && db >= 0 && (best.index < 0 || da + db < best.score))
        best = Fit{static_cast<int>(i), da + db, swap == 1};
      if (d.at(0) == d.at(1)) break;  // symmetric functor: one orientation is enough
    }
    if (best.index >= 0) out.push_back(best);
  }
  return out;
}

/// The fits with the lowest score (several: an ambiguity).
std::vector<Fit> nearest(const std::vector<Fit>& fits) {
  std::vector<Fit> out;
  for (const auto& f : fits) {
    if (out.empty() || f.score < out.front().score) {
      out = {f};
    } else if (f.score == out.front().score) {
      out.push_back(f);
    }
  }
  return out;
}

std::string namesOf(const std::vector<Candidate>& cands, const std::vector<Fit>& fits) {
  std::string s;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    s += (i == 0 ? "" : (i + 1 == fits.size() ? " and " : ", ")) +
         cands[static_cast<std::size_t>(fits[i].index)].info->name;
  }
  return s;
}

}  // namespace

void Dispatcher::build(const Registry& reg, ComponentFactory& factory, Scene& scene, Functors listed,
                       const Where& where, const std::vector<Planned>& planned) {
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
  // Inserted bodies come by the many: they may meet each other.
  for (const Planned& p : planned) {
    if (p.shapeType < 0 || p.shapeType >= nShapes_) continue;
    const auto s = static_cast<std::size_t>(p.shapeType);
    present[s] = 1;
    count[s] += 2;
    if (p.movable) movable[s] = 1;
    materialsOfShape[s].insert(p.material);
  }

  const bool autoBound = listed.bound.empty(), autoGeom = listed.geom.empty(), autoPhys = listed.phys.empty(),
             autoLaw = listed.law.empty();
  auto boundC = candidatesFor(reg, Kind::BoundFunctor, listed.bound);
  auto geomC = candidatesFor(reg, Kind::GeomFunctor, listed.geom);
  auto physC = candidatesFor(reg, Kind::PhysFunctor, listed.phys);
  auto lawC = candidatesFor(reg, Kind::LawFunctor, listed.law);

  // A picked registered type is built by the factory like a listed one: its defaults are
  // validated and evaluated, and their problems point at the (absent) list.
  auto realise = [&](Kind kind, Candidate& c, const std::string& ptr) -> const Component* {
    if (c.built) return c.built.get();
    const TypeInfo& t = *c.info;
    bool complete = true;
    for (const auto& p : t.schema.params()) {
      if (p.required) {
        diag.error(ptr, t.name + " would be picked automatically, but its parameter '" + p.name +
                            "' has no default: list it here with a value");
        complete = false;
      }
    }
    if (!complete) return nullptr;
    const std::size_t before = diag.problems().size();
    c.built = factory.build(kind, nlohmann::json{{"type", t.name}}, ptr);
    for (const auto& p : t.schema.params()) diag.repoint(before, ptr + "/" + pointerEscape(p.name), ptr);
    if (!c.built) {
      diag.error(ptr, t.name +
                          " would be picked automatically, but its defaults are refused: list it here with valid "
                          "values");
    }
    return c.built.get();
  };

  // The best law for (geometry, physics) among the candidates; laws are not symmetric.
  struct LawPick {
    std::vector<int> nearest;  // candidate indices at the best score
    int score = 0;
  };
  std::map<std::pair<std::string, std::string>, LawPick> lawCache;
  auto lawFor = [&](const std::string& g, const std::string& p) -> const LawPick& {
    auto [it, added] = lawCache.try_emplace({g, p});
    if (!added) return it->second;
    const auto lg = reg.lineage(g), lp = reg.lineage(p);
    LawPick& pick = it->second;
    for (std::size_t i = 0; i < lawC.size(); ++i) {
      const auto& d = lawC[i].info->dispatchTypes;
      const int dg = depthIn(lg, d.at(0)), dp = depthIn(lp, d.at(1));
      if (dg < 0 || dp < 0) continue;
      if (pick.nearest.empty() || dg + dp < pick.score) {
        pick.nearest = {static_cast<int>(i)};
        pick.score = dg + dp;
      } else if (dg + dp == pick.score) {
        pick.nearest.push_back(static_cast<int>(i));
      }
    }
    return pick;
  };
  std::map<std::pair<int, int>, std::vector<Fit>> physCache;
  auto physFits = [&](int ma, int mb) -> const std::vector<Fit>& {
    auto [it, added] = physCache.try_emplace({ma, mb});
    if (added) {
      it->second = pairFits(reg, physC, scene.materials[static_cast<std::size_t>(ma)]->typeName,
                            scene.materials[static_cast<std::size_t>(mb)]->typeName);
    }
    return it->second;
  };
  auto materialPairName = [&](int ma, int mb) {
    const auto& A = *scene.materials[static_cast<std::size_t>(ma)];
    const auto& B = *scene.materials[static_cast<std::size_t>(mb)];
    return "(" + A.typeName + " '" + A.label + "', " + B.typeName + " '" + B.label + "')";
  };

  // Bo1 table.
  scene.boundFunctors.assign(static_cast<std::size_t>(nShapes_), nullptr);
  for (int s = 0; s < nShapes_; ++s) {
    const auto us = static_cast<std::size_t>(s);
    if (!present[us]) continue;
    const auto lin = reg.lineage(shapeTypes[us]);
    std::vector<Fit> fits;
    for (std::size_t i = 0; i < boundC.size(); ++i) {
      const int d = depthIn(lin, boundC[i].info->dispatchTypes.at(0));
      if (d >= 0) fits.push_back({static_cast<int>(i), d, false});
    }
    const auto best = nearest(fits);
    if (best.empty()) {
      diag.error(where.bound, "no bound functor (Bo1) for shape " + shapeTypes[us] +
                                  (autoBound ? " among the registered ones (" : " in the list given (registered: ") +
                                  joinNames(reg.namesOfKind(Kind::BoundFunctor)) + ")");
      continue;
    }
    if (best.size() > 1) {
      diag.error(where.bound, "two bound functors fit shape " + shapeTypes[us] + ": " + namesOf(boundC, best) +
                                  "; list only one of them");
      continue;
    }
    const Component* f = realise(Kind::BoundFunctor, boundC[static_cast<std::size_t>(best[0].index)], where.bound);
    if (f == nullptr) continue;
    scene.boundFunctors[us] = static_cast<const BoundFunctor*>(f);
    report_.push_back("Bo1  " + shapeTypes[us] + " -> " + f->typeName);
  }

  // Ig2 table. Among the geometry functors that fit a shape pair, only those that complete
  // a chain count: for every material pair that can meet there, some physics functor makes
  // a physics type for which some law takes the functor's geometry. A plugin that brings
  // its own chain (Hertz geometry, Hertz physics, Hertz law) then does not compete with
  // another chain for materials it has no physics for. The chain's score (the lineage
  // distances of its three links) breaks the remaining ties; equal scores are reported.
  geom_.assign(static_cast<std::size_t>(nShapes_ * nShapes_), GeomSlot{});
  std::map<const Component*, int> geomIndex;
  struct PairUse {
    int a, b, geomIndex;
  };
  std::vector<PairUse> pairUses;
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
      const std::vector<Fit> fits = pairFits(reg, geomC, na, nb);
      if (fits.empty()) {
        diag.error(where.geom, "no geometry functor (Ig2) for the shape pair (" + na + ", " + nb + ")" +
                                   (autoGeom ? "; registered Ig2 functors: " : " in the list given; registered: ") +
                                   joinNames(reg.namesOfKind(Kind::GeomFunctor)));
        continue;
      }
      std::vector<Fit> complete;
      std::vector<std::string> chains;
      for (const Fit& f : fits) {
        const std::string& geomType = geomC[static_cast<std::size_t>(f.index)].info->produces;
        int chainScore = f.score;
        std::string chain = geomC[static_cast<std::size_t>(f.index)].info->name + " -> " + geomType;
        bool ok = true;
        for (int ma : materialsOfShape[ua]) {
          for (int mb : materialsOfShape[ub]) {
            int best = -1;
            std::string link;
            for (const Fit& p : physFits(std::min(ma, mb), std::max(ma, mb))) {
              const TypeInfo& pi = *physC[static_cast<std::size_t>(p.index)].info;
              const LawPick& law = lawFor(geomType, pi.produces);
              if (law.nearest.empty()) continue;
              if (best < 0 || p.score + law.score < best) {
                best = p.score + law.score;
                link =
                    pi.name + " -> " + pi.produces + " -> " + lawC[static_cast<std::size_t>(law.nearest[0])].info->name;
              }
            }
            if (best < 0) ok = false;
            chainScore += std::max(best, 0);
            if (ok && chain.find(link) == std::string::npos) chain += " + " + link;
          }
        }
        if (!ok) continue;
        complete.push_back({f.index, chainScore, f.swap});
        chains.push_back(chain);
      }
      // Without a complete chain the nearest functor is taken, so that the message names
      // the missing physics or law.
      std::vector<Fit> best = nearest(complete.empty() ? fits : complete);
      if (best.size() > 1) {
        std::string list;
        if (!complete.empty()) {
          for (std::size_t i = 0; i < complete.size(); ++i) {
            if (complete[i].score == best[0].score) list += "\n  " + chains[i];
          }
        }
        diag.error(where.geom,
                   "two geometry functors fit the shape pair (" + na + ", " + nb + "): " + namesOf(geomC, best) +
                       (complete.empty() ? std::string("; list only one of them")
                                         : "; each completes a contact chain for the materials present:" + list +
                                               "\n  choose one by listing its functors in the "
                                               "InteractionLoop's 'geometry' (and 'physics', 'laws')"));
        continue;
      }
      Candidate& cand = geomC[static_cast<std::size_t>(best[0].index)];
      const Component* functor = realise(Kind::GeomFunctor, cand, where.geom);
      if (functor == nullptr) continue;
      auto [it, added] = geomIndex.try_emplace(functor, static_cast<int>(geomUsed_.size()));
      if (added) geomUsed_.push_back({functor->typeName, cand.info->produces});
      const auto* f = static_cast<const GeomFunctor*>(functor);
      const bool swap = best[0].swap;
      // swap: the functor expects (b, a); a contact (a, b) must swap, (b, a) must not.
      geom_[ua * static_cast<std::size_t>(nShapes_) + ub] = GeomSlot{f, swap, it->second};
      geom_[ub * static_cast<std::size_t>(nShapes_) + ua] = GeomSlot{f, a == b ? false : !swap, it->second};
      report_.push_back("Ig2  (" + na + ", " + nb + ") -> " + functor->typeName + (swap ? " [swapped]" : ""));
      pairUses.push_back({a, b, it->second});
    }
  }

  // Ip2 table over the material pairs that can meet, each with the geometry types it meets
  // through; a physics functor counts if a law takes its physics with each of them.
  phys_.assign(static_cast<std::size_t>(nMaterials_ * nMaterials_), PhysSlot{});
  std::map<std::pair<int, int>, std::set<int>> geometriesOf;
  for (const auto& u : pairUses) {
    for (int ma : materialsOfShape[static_cast<std::size_t>(u.a)]) {
      for (int mb : materialsOfShape[static_cast<std::size_t>(u.b)])
        geometriesOf[{std::min(ma, mb), std::max(ma, mb)}].insert(u.geomIndex);
    }
  }
  std::map<const Component*, int> physIndex;
  std::set<std::pair<int, int>> combinations;  // (geometry index, physics index) that occur
  for (const auto& [mp, geoms] : geometriesOf) {
    const auto [ma, mb] = mp;
    const std::string pairName = materialPairName(ma, mb);
    const std::vector<Fit>& fits = physFits(ma, mb);
    if (fits.empty()) {
      diag.error(where.phys, "no physics functor (Ip2) for the material pair " + pairName +
                                 (autoPhys ? "; registered Ip2 functors: " : " in the list given; registered: ") +
                                 joinNames(reg.namesOfKind(Kind::PhysFunctor)));
      continue;
    }
    std::vector<Fit> complete;
    for (const Fit& f : fits) {
      const std::string& physType = physC[static_cast<std::size_t>(f.index)].info->produces;
      int score = f.score;
      bool ok = true;
      for (int g : geoms) {
        const LawPick& law = lawFor(geomUsed_[static_cast<std::size_t>(g)].producedType, physType);
        if (law.nearest.empty()) ok = false;
        score += law.score;
      }
      if (ok) complete.push_back({f.index, score, f.swap});
    }
    const std::vector<Fit> best = nearest(complete.empty() ? fits : complete);
    if (best.size() > 1) {
      diag.error(where.phys, "two physics functors fit the material pair " + pairName + ": " + namesOf(physC, best) +
                                 "; list only one of them");
      continue;
    }
    Candidate& cand = physC[static_cast<std::size_t>(best[0].index)];
    const Component* functor = realise(Kind::PhysFunctor, cand, where.phys);
    if (functor == nullptr) continue;
    auto [it, added] = physIndex.try_emplace(functor, static_cast<int>(physUsed_.size()));
    if (added) physUsed_.push_back({functor->typeName, cand.info->produces});
    const auto* f = static_cast<const PhysFunctor*>(functor);
    const bool swap = best[0].swap;
    phys_[static_cast<std::size_t>(ma * nMaterials_ + mb)] = PhysSlot{f, swap, it->second};
    phys_[static_cast<std::size_t>(mb * nMaterials_ + ma)] = PhysSlot{f, ma == mb ? false : !swap, it->second};
    report_.push_back("Ip2  " + pairName + " -> " + functor->typeName);
    for (int g : geoms) combinations.insert({g, it->second});
  }

  // Law table over the (geometry, physics) combinations that occur.
  nPhys_ = static_cast<int>(physUsed_.size());
  law_.assign(geomUsed_.size() * physUsed_.size(), nullptr);
  for (const auto& [gi, pi] : combinations) {
    const auto& g = geomUsed_[static_cast<std::size_t>(gi)];
    const auto& p = physUsed_[static_cast<std::size_t>(pi)];
    const LawPick& law = lawFor(g.producedType, p.producedType);
    if (law.nearest.empty()) {
      diag.error(where.law, "no contact law for geometry " + g.producedType + " (from " + g.functorName +
                                ") with physics " + p.producedType + " (from " + p.functorName + ")" +
                                (autoLaw ? "; registered laws: " : " in the list given; registered: ") +
                                joinNames(reg.namesOfKind(Kind::LawFunctor)));
      continue;
    }
    if (law.nearest.size() > 1) {
      std::vector<Fit> tied;
      for (int i : law.nearest) tied.push_back({i, law.score, false});
      diag.error(where.law, "two laws fit (" + g.producedType + ", " + p.producedType + "): " + namesOf(lawC, tied) +
                                "; list only one of them");
      continue;
    }
    const Component* functor = realise(Kind::LawFunctor, lawC[static_cast<std::size_t>(law.nearest[0])], where.law);
    if (functor == nullptr) continue;
    law_[static_cast<std::size_t>(gi) * physUsed_.size() + static_cast<std::size_t>(pi)] =
        static_cast<const LawFunctor*>(functor);
    const std::string line = "Law  (" + g.producedType + ", " + p.producedType + ") -> " + functor->typeName;
    if (std::find(report_.begin(), report_.end(), line) == report_.end()) report_.push_back(line);
  }

  // The (Ig2, law) pairs that offer a fused step, each once.
  fused_.clear();
  for (const GeomSlot& g : geom_) {
    if (g.functor == nullptr || g.index < 0) continue;
    for (int pi = 0; pi < nPhys_; ++pi) {
      const LawFunctor* law = law_[static_cast<std::size_t>(g.index * nPhys_ + pi)];
      if (law == nullptr) continue;
      const bool seen = std::any_of(fused_.begin(), fused_.end(),
                                    [&](const FusedPair& f) { return f.ig2 == g.functor && f.law == law; });
      if (seen) continue;
      if (FusedContactStep step = g.functor->fuse(*law)) fused_.push_back({g.functor, law, step});
    }
  }

  // What must stay alive: the listed functors, or the picked ones in registry order.
  auto keep = [](std::vector<std::shared_ptr<Component>>& list, const std::vector<Candidate>& cands) {
    if (!list.empty()) return;
    for (const auto& c : cands) {
      if (c.built) list.push_back(c.built);
    }
  };
  keep(listed.bound, boundC);
  keep(listed.geom, geomC);
  keep(listed.phys, physC);
  keep(listed.law, lawC);
  functors_ = std::move(listed);
}

std::string Dispatcher::describe(const Scene&) const {
  std::string s;
  for (const auto& line : report_) s += line + "\n";
  return s;
}

}  // namespace sudodem
