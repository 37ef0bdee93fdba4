// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "RenderState.hpp"

namespace sudodem {

/// A POV-Ray 3.7 scene of a RenderState: a camera framing the bodies' bounding box from a
/// view direction, lights, the walls behind the packing, every body (spheres and
/// superellipsoids as POV-Ray's primitives, other shapes as meshes) coloured by material or
/// by a per-body field, and a legend in front of the camera.
class PovScene {
 public:
  struct Options {
    int width = 800, height = 600;
    /// View direction (from the packing to the camera): azimuth from +x towards +y and
    /// elevation above the x-y plane, in degrees.
    double azimuth = -50, elevation = 28;
    bool orthographic = false;
    /// "material" or the name of a field of the state.
    std::string colorBy = "material";
    /// Field range of the colour bar (default: the field's min and max).
    std::optional<std::pair<double, double>> range;
    bool legend = true;
  };

  PovScene(const RenderState& state, Options options) : state_(state), opt_(std::move(options)) {}

  /// The whole .pov file.
  std::string str() const;

  /// The POV-Ray object of a superellipsoid of ours with semi-axes `semiAxes` and exponents
  /// eps1 (cross-sections normal to local z), eps2 (the profile along z), turned by `ori`
  /// and moved to `pos` (docs/shapes/superquadrics.md): POV-Ray's unit superellipsoid
  /// (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 is ours with e = eps1, n = eps2,
  /// scaled by the semi-axes. Without texture.
  static std::string superellipsoid(const Vector3r& semiAxes, Real eps1, Real eps2, const Quaternionr& ori,
                                    const Vector3r& pos);
  /// The colour of value t in [0, 1] on the colour bar (a perceptually ordered ramp, dark
  /// blue to yellow).
  static Vector3r ramp(double t);
  /// Colour of material index m.
  static Vector3r materialColor(int m);

 private:
  const RenderState& state_;
  Options opt_;
};

}  // namespace sudodem
