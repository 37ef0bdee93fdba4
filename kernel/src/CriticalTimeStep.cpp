// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/CriticalTimeStep.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "sudodem/ConvexShape.hpp"

namespace sudodem {

namespace {

enum class Stiffness { None, Young, Kn };

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

bool usable(double x) { return std::isfinite(x) && x > 0; }

}  // namespace

// The radius a P-wave crosses is the smallest one the shape has.
Real CriticalTimeStep::smallestRadius(const Shape& s) {
  if (const auto* c = dynamic_cast<const ConvexShape*>(&s)) return c->inscribedRadius();
  return s.boundingRadius();
}

const char* CriticalTimeStep::unlimitedReason() {
  return "no dynamic body has a material with a stiffness ('young' or 'Kn') and a positive size and mass";
}

CriticalTimeStep CriticalTimeStep::of(const Scene& scene) {
  CriticalTimeStep out;
  const auto& b = scene.bodies;
  // Through the declared attributes: the kernel knows no material type.
  std::vector<Stiffness> kind(scene.materials.size(), Stiffness::None);
  std::vector<double> value(scene.materials.size(), 0);
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    if (!scene.materials[m]) continue;
    double v = 0;
    if (scene.materials[m]->attribute("young", v)) {
      kind[m] = Stiffness::Young;
    } else if (scene.materials[m]->attribute("Kn", v)) {
      kind[m] = Stiffness::Kn;
    }
    value[m] = v;
  }
  double maxYoung = 0, maxKn = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto m = static_cast<std::size_t>(b.material[i]);
    if (m >= kind.size() || !usable(value[m])) continue;
    if (kind[m] == Stiffness::Young) maxYoung = std::max(maxYoung, value[m]);
    if (kind[m] == Stiffness::Kn) maxKn = std::max(maxKn, value[m]);
  }
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto id = static_cast<BodyId>(i);
    if (b.isFixed(id)) continue;
    const auto m = static_cast<std::size_t>(b.material[i]);
    if (m >= kind.size()) continue;
    if (kind[m] == Stiffness::Young && usable(maxYoung)) {
      const double r = b.shape[i] ? smallestRadius(*b.shape[i]) : 0;
      const double rho = scene.materials[m]->density;
      if (!usable(r) || !usable(rho)) continue;
      const double dt = r * std::sqrt(rho / maxYoung);
      if (dt < out.dt) {
        out.dt = dt;
        out.body = id;
        out.how = "r sqrt(rho/E) of body " + std::to_string(i) + " (r = " + num(r) + " m, rho = " + num(rho) +
                  " kg/m^3, E = " + num(maxYoung) + " Pa)";
      }
    } else if (kind[m] == Stiffness::Kn && usable(maxKn)) {
      const double mass = b.mass[i];
      if (!usable(mass)) continue;
      const double dt = std::sqrt(mass / maxKn);
      if (dt < out.dt) {
        out.dt = dt;
        out.body = id;
        out.how =
            "sqrt(m/Kn) of body " + std::to_string(i) + " (m = " + num(mass) + " kg, Kn = " + num(maxKn) + " N/m)";
      }
    }
  }
  return out;
}

}  // namespace sudodem
