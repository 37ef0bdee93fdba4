// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sudodem/Scene.hpp"
#include "sudodem/SurfaceMesh.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// What sudodem-render draws, whatever file it came from: bodies (each as the primitive
/// POV-Ray has for it, or a triangle mesh), walls, and the per-body numbers a picture can be
/// coloured by.
struct RenderState {
  enum class Kind { Sphere, Superellipsoid, Mesh };
  struct Body {
    long long id = 0;
    Kind kind = Kind::Mesh;
    Vector3r pos = Vector3r::Zero();
    Quaternionr ori = Quaternionr::Identity();
    Real radius = 0;                          ///< a sphere's radius; else the bounding radius
    Vector3r semiAxes = Vector3r::Zero();     ///< superellipsoid rx, ry, rz
    Real eps1 = 1, eps2 = 1;                  ///< superellipsoid exponents (docs/shapes/superquadrics.md)
    std::shared_ptr<const SurfaceMesh> mesh;  ///< Kind::Mesh, in the body frame
    int material = 0;
  };
  struct Wall {
    long long id = 0;
    int axis = 2;
    int sense = 0;
    Real position = 0;
  };

  std::vector<Body> bodies;
  std::vector<Wall> walls;
  std::vector<std::string> materialLabels;
  /// Per-body values by field name, parallel to `bodies`.
  std::map<std::string, std::vector<double>> fields;

  /// Every body of a loaded scene. `resolution`: the surface meshes' (SurfaceMesh).
  static RenderState fromScene(const Scene& scene, int resolution);
  /// Positions and orientations of a --dump-final file (id pos vel ori angVel a line) replace
  /// those of `state`, built from the scene the run started from (InputError when they do
  /// not fit: a body the scene does not have).
  void applyDump(const std::string& file);
  /// A step of the output-vtk plugin: `file` is its surfaces file (<base>-surfaces-<step>.vtu,
  /// or the particles or walls file of the step); the walls and particles files of the same
  /// step are read too when they are there (walls; fields from the particles' arrays).
  static RenderState fromVtk(const std::string& file);
  /// Adds the fields every state has (id, material, x, y, z).
  void addGeometricFields();
  /// The bodies' bounding box (walls left out); false if there is no body.
  bool bounds(Vector3r& lo, Vector3r& hi) const;
};

}  // namespace sudodem
