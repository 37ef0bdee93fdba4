// SPDX-License-Identifier: GPL-3.0-or-later
// Micromechanics on hand-built contact networks: fabric tensor, coordination numbers
// (plain and without rattlers), porosity and stress for a given or a wall-box volume, and
// the error when neither is available.

#include <gtest/gtest.h>

#include <numbers>

#include "Micromechanics.hpp"
#include "TestScene.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"

namespace triaxial_test {
namespace {

using sudodem::triaxial::Micromechanics;

double attr(const Micromechanics& m, const std::string& n) {
  double v = 0;
  EXPECT_TRUE(m.attribute(n, v)) << n;
  return v;
}

TEST(Micromechanics, FabricCoordinationAndPorosityOfAKnownNetwork) {
  // Four unit balls: 0-1 along x, 0-2 along y, 0-3 along z, and a rattler 4 with no contact;
  // ball 1 also touches a wall (not counted in fabric or coordination).
  Scene s;
  for (const Vector3r& x :
       {Vector3r(0, 0, 0), Vector3r(2, 0, 0), Vector3r(0, 2, 0), Vector3r(0, 0, 2), Vector3r(9, 9, 9)})
    addBall(s, 1, x);
  const auto w = addWall(s, 0, -1, Vector3r(3, 0, 0));
  addContact(s, 0, 1, Vector3r::UnitX(), Vector3r(1, 0, 0), 2);
  addContact(s, 0, 2, Vector3r::UnitY(), Vector3r(0, 1, 0), 2);
  addContact(s, 0, 3, Vector3r::UnitZ(), Vector3r(0, 0, 1), 2);
  addContact(s, w, 1, -Vector3r::UnitX(), Vector3r(3, 0, 0), 2);
  const auto m = sudodem::make<Micromechanics>({{"volume", 100.0}});
  m->setup(s);
  EXPECT_NEAR(attr(*m, "fabric.xx"), 1.0 / 3, 1e-15);
  EXPECT_NEAR(attr(*m, "fabric.yy"), 1.0 / 3, 1e-15);
  EXPECT_NEAR(attr(*m, "fabric.zz"), 1.0 / 3, 1e-15);
  EXPECT_EQ(attr(*m, "fabric.xy"), 0);
  EXPECT_EQ(attr(*m, "contacts"), 3);
  EXPECT_EQ(attr(*m, "wallContacts"), 1);
  EXPECT_EQ(attr(*m, "particles"), 5);
  EXPECT_NEAR(attr(*m, "coordination"), 2.0 * 3 / 5, 1e-15);
  // Balls 1, 2, 3 have one contact, ball 4 none: four rattlers; ball 0 alone keeps
  // (2 Nc - N1) / (Np - N0 - N1) = (6 - 3) / 1.
  EXPECT_EQ(attr(*m, "rattlers"), 4);
  EXPECT_NEAR(attr(*m, "mechanicalCoordination"), 3, 1e-15);
  const double vs = 5 * 4.0 / 3 * std::numbers::pi;
  EXPECT_NEAR(attr(*m, "solidVolume"), vs, 1e-12);
  EXPECT_NEAR(attr(*m, "porosity"), 1 - vs / 100, 1e-15);
  EXPECT_NEAR(attr(*m, "voidRatio"), 100 / vs - 1, 1e-13);
  // Stress: three particle contacts of 2 N over branch 2 m, and the wall contact with
  // branch 1 m (wall plane to the centre of ball 1): xx = (4 + 2) / V.
  EXPECT_NEAR(attr(*m, "stress.xx"), 6.0 / 100, 1e-15);
  EXPECT_NEAR(attr(*m, "stress.yy"), 4.0 / 100, 1e-15);
  const auto noWalls = sudodem::make<Micromechanics>({{"volume", 100.0}, {"wallContacts", false}});
  noWalls->setup(s);
  EXPECT_NEAR(attr(*noWalls, "stress.xx"), 4.0 / 100, 1e-15);
}

TEST(Micromechanics, VolumeFromTheWallBoxOrAnError) {
  Scene s;
  addBall(s, 0.5, Vector3r(0.5, 0.5, 0.5));
  const auto none = sudodem::make<Micromechanics>();
  try {
    none->setup(s);
    FAIL() << "no error";
  } catch (const sudodem::ParamError& e) {
    EXPECT_EQ(e.pointer(), "/volume");
  }
  addWall(s, 0, 1, Vector3r(0, 0, 0));
  addWall(s, 0, -1, Vector3r(2, 0, 0));
  addWall(s, 1, 1, Vector3r(0, 0, 0));
  addWall(s, 1, -1, Vector3r(0, 3, 0));
  addWall(s, 2, 1, Vector3r(0, 0, -1));
  addWall(s, 2, -1, Vector3r(0, 0, 1));
  const auto box = sudodem::make<Micromechanics>();
  box->setup(s);
  EXPECT_DOUBLE_EQ(box->volume(), 12);
  EXPECT_NEAR(attr(*box, "porosity"), 1 - std::numbers::pi / 6 / 12, 1e-15);
}

}  // namespace
}  // namespace triaxial_test
