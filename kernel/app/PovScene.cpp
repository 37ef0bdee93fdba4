// SPDX-License-Identifier: GPL-3.0-or-later
#include "PovScene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

namespace sudodem {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

std::string vec(const Vector3r& v) {
  // One snprintf: GCC 12 reports a false -Wrestrict for "<" + std::string&&.
  char buf[100];
  std::snprintf(buf, sizeof buf, "<%.7g, %.7g, %.7g>", v.x(), v.y(), v.z());
  return buf;
}

/// POV-Ray's `matrix` takes row vectors (p' = p M): the rotation's columns are its rows.
std::string matrix(const Matrix3r& R, const Vector3r& t) {
  std::string s = "matrix <";
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) s += num(R(r, c)) + ", ";
  }
  return s + num(t.x()) + ", " + num(t.y()) + ", " + num(t.z()) + ">";
}

std::string label(double v) {
  char buf[32];
  // Counts and ids as integers (2102, not 2.1e+03).
  if (std::abs(v) < 1e7 && v == std::round(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Quotes a string for a POV-Ray text object.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string meshDeclaration(const SurfaceMesh& m, const std::string& name) {
  // Smooth normals where the surface is smooth, the face's own where it has an edge (a
  // polyhedron's faces, a cylinder's rim): a vertex normal further than 30 degrees from a
  // face's normal means an edge there.
  std::vector<Vector3r> faceNormal(m.triangles.size()), vertexNormal(m.vertices.size(), Vector3r::Zero());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vector3r n =
        (m.vertices[static_cast<std::size_t>(tri[1])] - m.vertices[static_cast<std::size_t>(tri[0])])
            .cross(m.vertices[static_cast<std::size_t>(tri[2])] - m.vertices[static_cast<std::size_t>(tri[0])]);
    faceNormal[t] = n.norm() > 0 ? n.normalized() : Vector3r::UnitZ();
    for (int k : tri) vertexNormal[static_cast<std::size_t>(k)] += n;
  }
  for (auto& n : vertexNormal) n = n.norm() > 0 ? n.normalized() : Vector3r::UnitZ();
  const double edge = std::cos(30.0 * std::numbers::pi / 180.0);
  std::string s = "#declare " + name + " = mesh2 {\n  vertex_vectors { " + std::to_string(m.vertices.size());
  for (const auto& v : m.vertices) s += ", " + vec(v);
  s += " }\n  normal_vectors { " + std::to_string(m.vertices.size() + m.triangles.size());
  for (const auto& n : vertexNormal) s += ", " + vec(n);
  for (const auto& n : faceNormal) s += ", " + vec(n);
  s += " }\n  face_indices { " + std::to_string(m.triangles.size());
  for (const auto& t : m.triangles)
    s += ", <" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ">";
  s += " }\n  normal_indices { " + std::to_string(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    bool smooth = true;
    for (int k : tri) smooth = smooth && vertexNormal[static_cast<std::size_t>(k)].dot(faceNormal[t]) > edge;
    if (smooth) {
      s += ", <" + std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ">";
    } else {
      const std::string f = std::to_string(m.vertices.size() + t);
      s += ", <" + f + ", " + f + ", " + f + ">";
    }
  }
  return s + " }\n}\n";
}

std::string finish() { return "finish { ambient 0.18 diffuse 0.72 phong 0.35 phong_size 40 }"; }

}  // namespace

std::string PovScene::superellipsoid(const Vector3r& semiAxes, Real eps1, Real eps2, const Quaternionr& ori,
                                     const Vector3r& pos) {
  return "superellipsoid { <" + num(eps1) + ", " + num(eps2) + "> scale " + vec(semiAxes) + " " +
         matrix(ori.toRotationMatrix(), pos) + " }";
}

Vector3r PovScene::ramp(double t) {
  // Sampled from a perceptually uniform blue-green-yellow ramp (viridis-like), linear between.
  static const Vector3r stops[] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                   {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                   {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318},
                                   {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144}};
  constexpr int n = sizeof(stops) / sizeof(stops[0]);
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (n - 1);
  const int k = std::min(n - 2, static_cast<int>(t));
  return stops[k] + (t - k) * (stops[k + 1] - stops[k]);
}

Vector3r PovScene::materialColor(int m) {
  static const Vector3r palette[] = {{0.90, 0.47, 0.18}, {0.22, 0.49, 0.75}, {0.32, 0.69, 0.30}, {0.86, 0.20, 0.22},
                                     {0.58, 0.36, 0.70}, {0.95, 0.80, 0.22}, {0.60, 0.38, 0.22}, {0.93, 0.52, 0.74},
                                     {0.45, 0.45, 0.45}, {0.10, 0.70, 0.75}};
  constexpr int n = sizeof(palette) / sizeof(palette[0]);
  return palette[((m % n) + n) % n];
}

std::string PovScene::str() const {
  const RenderState& st = state_;
  Vector3r lo, hi;
  if (!st.bounds(lo, hi)) lo = hi = Vector3r::Zero();
  // The packing's box reaches the walls' planes, as far as they are near: a wall far from the
  // particles (an open box's lid) is not framed.
  const Real size0 = std::max<Real>((hi - lo).maxCoeff(), 1e-9);
  Vector3r boxLo = lo, boxHi = hi;
  for (const auto& w : st.walls) {
    if (w.position < lo[w.axis] && lo[w.axis] - w.position < 0.5 * size0) boxLo[w.axis] = w.position;
    if (w.position > hi[w.axis] && w.position - hi[w.axis] < 0.5 * size0) boxHi[w.axis] = w.position;
  }
  const Vector3r centre = 0.5 * (boxLo + boxHi);
  const Real size = std::max<Real>((boxHi - boxLo).maxCoeff(), 1e-9);

  const double az = opt_.azimuth * std::numbers::pi / 180, el = opt_.elevation * std::numbers::pi / 180;
  const Vector3r toCamera(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vector3r forward = -toCamera;
  // Up is +z unless the camera looks along z; then +y (a top view shows x to the right).
  const Vector3r sky = std::abs(toCamera.z()) > 0.999 ? Vector3r(Vector3r::UnitY() * (toCamera.z() > 0 ? 1 : -1))
                                                      : Vector3r(Vector3r::UnitZ());
  const Vector3r right = forward.cross(sky).normalized();
  const Vector3r up = right.cross(forward).normalized();

  const double aspect = static_cast<double>(opt_.width) / opt_.height;
  const double hfov = 36.0 * std::numbers::pi / 180;
  const double tanH = std::tan(hfov / 2), tanV = tanH / aspect;
  // Colour bar on the right: the packing is framed in the left part of the picture.
  const bool fieldColours = opt_.colorBy != "material";
  std::set<int> usedMaterials;
  for (const auto& b : st.bodies) usedMaterials.insert(b.material);
  const bool legend = opt_.legend && (fieldColours || usedMaterials.size() > 1);
  const double frameRight = legend ? 0.56 : 1.0;  // screen x of the frame's right edge
  const double frameHalf = (1.0 + frameRight) / 2, frameMid = frameRight - frameHalf;
  const double margin = 1.06;

  // Corners in the camera frame: (x along right, y along up, depth towards the camera).
  std::vector<Vector3r> corners;
  for (int k = 0; k < 8; ++k) {
    const Vector3r c((k & 1) ? boxHi.x() : boxLo.x(), (k & 2) ? boxHi.y() : boxLo.y(), (k & 4) ? boxHi.z() : boxLo.z());
    const Vector3r d = c - centre;
    corners.emplace_back(d.dot(right), d.dot(up), d.dot(toCamera));
  }
  double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300, zMax = -1e300;
  for (const auto& c : corners) {
    xMin = std::min(xMin, c.x()), xMax = std::max(xMax, c.x());
    yMin = std::min(yMin, c.y()), yMax = std::max(yMax, c.y());
    zMax = std::max(zMax, c.z());
  }
  const double xc = 0.5 * (xMin + xMax), yc = 0.5 * (yMin + yMax);
  double distance = 0;
  for (const auto& c : corners) {
    distance = std::max(distance, c.z() + margin * std::abs(c.x() - xc) / (tanH * frameHalf));
    distance = std::max(distance, c.z() + margin * std::abs(c.y() - yc) / tanV);
  }
  distance = std::max(distance, zMax + 0.1 * size);
  double orthoHalfH = 0;
  if (opt_.orthographic) {
    orthoHalfH = margin * std::max(0.5 * (yMax - yMin), 0.5 * (xMax - xMin) / (aspect * frameHalf));
    orthoHalfH = std::max(orthoHalfH, 1e-9);
    distance = zMax + size;
  }
  // The frame's centre sits at screen x = frameMid: move the camera the other way.
  const double shift = opt_.orthographic ? -frameMid * orthoHalfH * aspect : -frameMid * tanH * distance;
  const Vector3r lookCentre = centre + (xc + shift) * right + yc * up;
  const Vector3r location = lookCentre + distance * toCamera;

  std::string s = "// Written by sudodem-render (SudoDEM-NG).\n#version 3.7;\n";
  s += "global_settings { assumed_gamma 1.0 ambient_light rgb <1, 1, 1> }\n";
  s += "background { rgb <0.97, 0.97, 0.98> }\n";
  if (opt_.orthographic) {
    s += "camera { orthographic location " + vec(location) + " direction " + vec(forward) + " right " +
         vec(2 * orthoHalfH * aspect * right) + " up " + vec(2 * orthoHalfH * up) + " }\n";
  } else {
    // Explicit vectors, no look_at: the picture's right is `right` in our right-handed frame.
    s += "camera { perspective location " + vec(location) + " direction " + vec(0.5 / tanV * forward) + " right " +
         vec(aspect * right) + " up " + vec(up) + " }\n";
  }
  const Real far = distance + size;
  s += "light_source { " + vec(location + far * (0.6 * up - 0.5 * right)) + " color rgb <1, 1, 1> }\n";
  s += "light_source { " + vec(location + 0.3 * far * right) + " color rgb <0.35, 0.35, 0.38> shadowless }\n";

  // Walls: those behind the packing as panels (the floor opaque, side walls see-through),
  // those seen edge-on as thin lines, those in front (they would hide the particles) not at all.
  // Along an axis that walls close, a panel ends near them; along an open one it reaches
  // well past the particles (a floor under a lone sphere holds its shadow).
  Vector3r pad = Vector3r::Constant(0.25 * size);
  for (const auto& w : st.walls) pad[w.axis] = 0.02 * size;
  const Real thick = 0.004 * size;
  for (const auto& w : st.walls) {
    const int a = w.axis, u = (a + 1) % 3, v = (a + 2) % 3;
    Vector3r wlo = boxLo, whi = boxHi;
    wlo[u] -= pad[u], whi[u] += pad[u], wlo[v] -= pad[v], whi[v] += pad[v];
    const double facing = toCamera[a] * (w.position - centre[a]);
    const bool edgeOn = std::abs(toCamera[a]) < 0.05;
    if (!edgeOn && facing > 0) continue;
    // The slab lies behind the plane, seen from the packing.
    const double back = w.position <= centre[a] ? -1 : 1;
    if (edgeOn) {
      // A line, not a slab reaching towards the camera: along the axis the camera looks down,
      // only as deep as the packing.
      for (int k : {u, v}) {
        if (std::abs(toCamera[k]) > 0.7) wlo[k] = boxLo[k] - thick, whi[k] = boxHi[k] + thick;
      }
    }
    wlo[a] = w.position + (back < 0 ? -thick : 0);
    whi[a] = w.position + (back < 0 ? 0 : thick);
    if (edgeOn) {
      s += "box { " + vec(wlo) + ", " + vec(whi) + " pigment { rgb <0.35, 0.35, 0.38> } finish { ambient 0.6 } }\n";
    } else if (a == 2) {
      s += "box { " + vec(wlo) + ", " + vec(whi) +
           " pigment { rgb <0.86, 0.86, 0.84> } finish { ambient 0.25 diffuse 0.7 } }\n";
    } else {
      s += "box { " + vec(wlo) + ", " + vec(whi) +
           " pigment { rgbt <0.80, 0.85, 0.92, 0.55> } finish { ambient 0.3 diffuse 0.5 } no_shadow }\n";
    }
  }

  // Colours.
  std::vector<double> values;
  double vmin = 0, vmax = 1;
  if (fieldColours) {
    values = st.fields.at(opt_.colorBy);
    vmin = 1e300, vmax = -1e300;
    for (double x : values) {
      if (!std::isfinite(x)) continue;
      vmin = std::min(vmin, x), vmax = std::max(vmax, x);
    }
    if (vmin > vmax) vmin = vmax = 0;
    if (opt_.range) vmin = opt_.range->first, vmax = opt_.range->second;
  }
  auto colourOf = [&](std::size_t k) {
    if (!fieldColours) return materialColor(st.bodies[k].material);
    const double span = vmax - vmin;
    return ramp(span > 0 ? (values[k] - vmin) / span : 0.5);
  };

  std::map<const SurfaceMesh*, std::string> declared;
  for (std::size_t k = 0; k < st.bodies.size(); ++k) {
    const auto& b = st.bodies[k];
    const std::string tex = " texture { pigment { rgb " + vec(colourOf(k)) + " } " + finish() + " }";
    switch (b.kind) {
      case RenderState::Kind::Sphere:
        s += "sphere { " + vec(b.pos) + ", " + num(b.radius) + tex + " }\n";
        break;
      case RenderState::Kind::Superellipsoid: {
        std::string obj = superellipsoid(b.semiAxes, b.eps1, b.eps2, b.ori, b.pos);
        obj.insert(obj.size() - 2, tex);
        s += obj + "\n";
        break;
      }
      case RenderState::Kind::Mesh: {
        auto it = declared.find(b.mesh.get());
        if (it == declared.end()) {
          const std::string name = "Mesh" + std::to_string(declared.size());
          s += meshDeclaration(*b.mesh, name);
          it = declared.emplace(b.mesh.get(), name).first;
        }
        s += "object { " + it->second + " " + matrix(b.ori.toRotationMatrix(), b.pos) + tex + " }\n";
        break;
      }
    }
  }

  if (legend) {
    // In front of the camera, nearer than any body: a point (sx, sy) of the screen, both in
    // [-1, 1], and sizes in units of half the picture's height.
    const double depth = 0.5 * (distance - zMax);
    const double halfH = opt_.orthographic ? orthoHalfH : depth * tanV;
    const double halfW = halfH * aspect;
    auto at = [&](double sx, double sy) {
      return Vector3r(location + depth * forward + sx * halfW * right + sy * halfH * up);
    };
    const std::string flat = " finish { ambient 1 diffuse 0 } no_shadow";
    auto text = [&](const std::string& t, double sx, double sy, double height) {
      Matrix3r R;
      R.col(0) = right, R.col(1) = up, R.col(2) = forward;
      return "text { ttf \"cyrvetic.ttf\" " + quoted(t) + " 0.01, 0 pigment { rgb <0.1, 0.1, 0.12> }" + flat +
             " scale " + num(height * halfH) + " " + matrix(R, at(sx, sy)) + " }\n";
    };
    const double th = 0.065;  // text height, in half-heights
    if (fieldColours) {
      const int segments = 48;
      const double x0 = 0.64, x1 = 0.70, y0 = -0.62, y1 = 0.62;
      for (int i = 0; i < segments; ++i) {
        const double t0 = static_cast<double>(i) / segments, t1 = static_cast<double>(i + 1) / segments;
        const Vector3r c = ramp((t0 + t1) / 2);
        // A unit box turned into the screen plane (a box given by two corners would be aligned
        // with the scene's axes, not the screen's).
        Matrix3r M;
        M.col(0) = (x1 - x0) * halfW * right, M.col(1) = (t1 - t0) * (y1 - y0) * halfH * up,
        M.col(2) = 0.002 * depth * forward;
        s += "box { <0, 0, 0>, <1, 1, 1> pigment { rgb " + vec(c) + " }" + flat + " " +
             matrix(M, at(x0, y0 + t0 * (y1 - y0))) + " }\n";
      }
      s += text(label(vmax), x1 + 0.03, y1 - th / 2, th);
      s += text(label(vmin), x1 + 0.03, y0 - th / 2, th);
      s += text(opt_.colorBy, x0, y1 + 0.06, th * 1.15);
    } else {
      double y = 0.62;
      for (int m : usedMaterials) {
        const std::string name =
            m >= 0 && static_cast<std::size_t>(m) < st.materialLabels.size() ? st.materialLabels[m] : std::to_string(m);
        s += "sphere { " + vec(at(0.64, y + th * 0.35)) + ", " + num(0.035 * halfH) + " pigment { rgb " +
             vec(materialColor(m)) + " }" + flat + " }\n";
        s += text(name, 0.68, y, th);
        y -= 1.6 * th;
      }
    }
  }
  return s;
}

}  // namespace sudodem
