// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "Fakes.hpp"
#include "sudodem/kernel/Kernel.hpp"
#include "sudodem/kernel/Registry.hpp"

namespace sudodem {
namespace {

using fakes::contains;

TEST(Registry, AddFindAndOfKind) {
  Registry r;
  r.setCurrentPlugin("p1");
  fakes::component<fakes::FakeBall>(r, Kind::Shape, "Zed", "a shape");
  fakes::component<fakes::FakeBall>(r, Kind::Shape, "Alpha", "another shape");
  fakes::component<fakes::FakeMat>(r, Kind::Material, "M", "a material");

  const TypeInfo* t = r.find("Zed");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->name, "Zed");
  EXPECT_EQ(t->kind, Kind::Shape);
  EXPECT_EQ(t->doc, "a shape");
  EXPECT_EQ(t->plugin, "p1");
  ASSERT_NE(t->schema.find("radius"), nullptr);
  EXPECT_TRUE(fakes::deref(t->schema.find("radius")).required);

  EXPECT_EQ(r.find("Nope"), nullptr);
  EXPECT_NE(r.find(Kind::Shape, "Zed"), nullptr);
  EXPECT_EQ(r.find(Kind::Material, "Zed"), nullptr) << "find(kind, name) must check the kind";

  const auto shapes = r.ofKind(Kind::Shape);
  ASSERT_EQ(shapes.size(), 2u);
  for (const auto* s : shapes) EXPECT_EQ(s->kind, Kind::Shape);
  EXPECT_EQ(r.namesOfKind(Kind::Shape), (std::vector<std::string>{"Alpha", "Zed"}));
  EXPECT_EQ(r.namesOfKind(Kind::Material), (std::vector<std::string>{"M"}));
  EXPECT_TRUE(r.namesOfKind(Kind::Engine).empty());
  EXPECT_EQ(r.all().size(), 3u);
}

TEST(Registry, FactoryBuildsTheRegisteredClass) {
  Registry r;
  fakes::component<fakes::FakeBall>(r, Kind::Shape, "Ball", "a shape");
  const TypeInfo* t = r.find("Ball");
  ASSERT_NE(t, nullptr);
  auto c = t->factory(Params(nlohmann::json{{"radius", 2.0}, {"label", ""}}));
  auto* b = dynamic_cast<fakes::FakeBall*>(c.get());
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->radius, 2.0);
  EXPECT_EQ(b->volume(), 8.0);
}

TEST(Registry, FunctorHelpersRecordDispatchTypes) {
  Registry r;
  fakes::addIg2(r, "Ig2_P_Q", "P", "Q", "GeomPQ");
  fakes::addIp2(r, "Ip2_M_N", "M", "N", "PhysMN");
  fakes::addLaw(r, "Law_G_P", "G", "P");
  fakes::boundFunctor<fakes::FakeBound>(r, "Bo1_P", "P", "bounds");
  const TypeInfo* g = r.find("Ig2_P_Q");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->kind, Kind::GeomFunctor);
  EXPECT_EQ(g->dispatchTypes, (std::vector<std::string>{"P", "Q"}));
  EXPECT_EQ(g->produces, "GeomPQ");
  const TypeInfo* p = r.find("Ip2_M_N");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->kind, Kind::PhysFunctor);
  EXPECT_EQ(p->dispatchTypes, (std::vector<std::string>{"M", "N"}));
  EXPECT_EQ(p->produces, "PhysMN");
  const TypeInfo* l = r.find("Law_G_P");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->kind, Kind::LawFunctor);
  EXPECT_EQ(l->dispatchTypes, (std::vector<std::string>{"G", "P"}));
  const TypeInfo* b = r.find("Bo1_P");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->kind, Kind::BoundFunctor);
  EXPECT_EQ(b->dispatchTypes, (std::vector<std::string>{"P"}));
}

TEST(Registry, DuplicateTypeNameNamesBothPlugins) {
  Registry r;
  r.setCurrentPlugin("first-plugin");
  fakes::component<fakes::FakeBall>(r, Kind::Shape, "Dup", "a shape");
  r.setCurrentPlugin("second-plugin");
  try {
    // Names are unique across kinds: a material may not take a shape's name either.
    fakes::component<fakes::FakeMat>(r, Kind::Material, "Dup", "a material");
    FAIL() << "a duplicate type name must be refused";
  } catch (const RegistryError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "'Dup'")) << m;
    EXPECT_TRUE(contains(m, "'first-plugin'")) << m;
    EXPECT_TRUE(contains(m, "'second-plugin'")) << m;
  }
  // The first registration stays.
  ASSERT_NE(r.find("Dup"), nullptr);
  EXPECT_EQ(fakes::deref(r.find("Dup")).plugin, "first-plugin");
  EXPECT_EQ(fakes::deref(r.find("Dup")).kind, Kind::Shape);
}

class Undocumented : public fakes::FakeBall {
 public:
  static void declare(Declaration<Undocumented>& d) {
    d.real("radius", &Undocumented::radius, 0, "size of the fake shape").required();
    d.real("mystery", &Undocumented::mystery, 1, "");
  }
  Real mystery = 1;
};

TEST(Registry, ParameterWithoutDocStringIsRefused) {
  Registry r;
  r.setCurrentPlugin("sloppy");
  try {
    fakes::component<Undocumented>(r, Kind::Shape, "Undocumented", "a shape with an undocumented parameter");
    FAIL() << "a parameter without a doc string must be refused";
  } catch (const RegistryError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "'mystery'")) << m;
    EXPECT_TRUE(contains(m, "Undocumented")) << m;
    EXPECT_TRUE(contains(m, "'sloppy'")) << m;
    EXPECT_TRUE(contains(m, "doc")) << m;
  }
  EXPECT_EQ(r.find("Undocumented"), nullptr);
}

TEST(Registry, TypeWithoutNameIsRefused) {
  Registry r;
  TypeInfo t;
  t.kind = Kind::Shape;
  t.doc = "nameless";
  EXPECT_THROW(r.add(t), RegistryError);
}

TEST(Registry, LineageIsBreadthFirstNearestFirst) {
  Registry r;
  // D stands in for C and X; C for B; B for A; X for A too (A must appear once).
  r.declareType("C", {"B"});
  r.declareType("B", {"A"});
  r.declareType("X", {"A"});
  TypeInfo d;
  d.kind = Kind::Material;
  d.name = "D";
  d.doc = "a material";
  d.bases = {"C", "X"};
  d.factory = [](const Params& p) -> std::shared_ptr<Component> { return construct<fakes::FakeMat>(p); };
  r.add(d);
  EXPECT_EQ(r.lineage("D"), (std::vector<std::string>{"D", "C", "X", "B", "A"}));
  EXPECT_EQ(r.lineage("C"), (std::vector<std::string>{"C", "B", "A"}));
  EXPECT_EQ(r.lineage("A"), (std::vector<std::string>{"A"}));
  EXPECT_EQ(r.lineage("Unknown"), (std::vector<std::string>{"Unknown"}));
}

TEST(Registry, LineageSurvivesCycles) {
  Registry r;
  r.declareType("P", {"Q"});
  r.declareType("Q", {"P"});
  EXPECT_EQ(r.lineage("P"), (std::vector<std::string>{"P", "Q"}));
}

TEST(Registry, DeclaringATypeTwiceByTwoPluginsIsRefused) {
  Registry r;
  r.setCurrentPlugin("one");
  r.declareType("G", {});
  r.declareType("G", {});  // the same plugin may repeat itself
  r.setCurrentPlugin("two");
  try {
    r.declareType("G", {"H"});
    FAIL() << "two plugins declaring the same type must be refused";
  } catch (const RegistryError& e) {
    EXPECT_TRUE(contains(e.what(), "'one'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "'two'")) << e.what();
  }
  EXPECT_EQ(r.lineage("G"), (std::vector<std::string>{"G"}));
}

TEST(Registry, KernelHasItsOwnRegistryWithTheInteractionLoop) {
  Kernel a, b;
  const TypeInfo* il = a.registry().find(Kind::Engine, "InteractionLoop");
  ASSERT_NE(il, nullptr);
  EXPECT_EQ(il->plugin, "core");
  EXPECT_FALSE(il->doc.empty());
  // No global singleton: registering into one kernel leaves the other alone.
  fakes::component<fakes::FakeBall>(a.registry(), Kind::Shape, "OnlyInA", "a shape");
  EXPECT_NE(a.registry().find("OnlyInA"), nullptr);
  EXPECT_EQ(b.registry().find("OnlyInA"), nullptr);
}

TEST(Registry, KindAndParamTypeNames) {
  EXPECT_STREQ(kindName(Kind::Shape), "Shape");
  EXPECT_STREQ(kindName(Kind::GeomFunctor), "GeomFunctor");
  EXPECT_STREQ(kindName(Kind::Generator), "Generator");
  EXPECT_STREQ(paramTypeName(ParamType::Float), "real");
  EXPECT_STREQ(paramTypeName(ParamType::ComponentList), "list of components");
}

}  // namespace
}  // namespace sudodem
