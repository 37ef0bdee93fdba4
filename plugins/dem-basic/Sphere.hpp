// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Shape.hpp"

namespace sudodem {

class Sphere : public Shape {
 public:
  explicit Sphere(const Params& p);
  static Schema schema();

  Real radius;

  Real volume() const override;
  MassProperties massProperties(Real density) const override;
  Real boundingRadius() const override { return radius; }
};

}  // namespace sudodem
