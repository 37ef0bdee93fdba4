// SPDX-License-Identifier: GPL-3.0-or-later
#include "Grid.hpp"

#include "sudodem/ParamError.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sudodem {

namespace {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace

void Grid::declare(Declaration<Grid>& d) {
  d.json("counts", &Grid::countsGiven_, nullptr,
         "nodes along each axis, [nx, ny, nz] (positive integers; [nx, ny] in a 2D scene); bodies are made with i "
         "fastest, then j, then k, and the template may use the variables i, j, k (0-based node indices) and n "
         "(0-based body number)")
      .required();
  d.vector3("spacing", &Grid::spacing_, {0, 0, 0},
            "distance between neighbouring nodes along x, y, z: node (i, j, k) is at origin + (i*sx, j*sy, k*sz), "
            "added to the template's 'pos' (with [0, 0, 0] the template places the bodies itself from i, j, k)")
      .units("m");
  d.vector3("origin", &Grid::origin_, {0, 0, 0}, "position of node (0, 0, 0), added to the template's 'pos'")
      .units("m");
}

void Grid::configure() {
  const nlohmann::json& c = countsGiven_;
  if (!c.is_array() || (c.size() != 2 && c.size() != 3)) {
    throw ParamError(
        "/counts", "'counts' must be an array [nx, ny, nz] of positive integers ([nx, ny] in 2D), not " + describe(c));
  }
  given_ = c.size();
  long long total = 1;
  for (std::size_t a = 0; a < c.size(); ++a) {
    const auto& v = c[a];
    const std::string where = "'counts'[" + std::to_string(a) + "]";
    const std::string ptr = "/counts/" + std::to_string(a);
    long long n = 0;
    if (v.is_number_integer() || v.is_number_unsigned()) {
      n = v.get<long long>();
    } else if (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>() &&
               std::abs(v.get<double>()) < 1e15) {
      n = static_cast<long long>(v.get<double>());
    } else if (v.is_string()) {
      throw ParamError(ptr, where +
                                " must be a positive integer; expressions are not accepted in 'counts', "
                                "write the number (not " +
                                describe(v) + ")");
    } else {
      throw ParamError(ptr, where + " must be a positive integer, not " + describe(v));
    }
    if (n < 1) throw ParamError(ptr, where + " must be a positive integer, not " + std::to_string(n));
    counts_[a] = n;
    if (total > std::numeric_limits<BodyId>::max() / n) {
      throw ParamError("/counts", "'counts' " + describe(c) + " asks for more bodies than a scene can hold (" +
                                      std::to_string(std::numeric_limits<BodyId>::max()) + ")");
    }
    total *= n;
  }
}

long long Grid::plannedBodies(int dimension) const {
  // A grid that does not fit the dimension makes nothing: generate() refuses it.
  if ((dimension == 3 && given_ == 2) || (dimension == 2 && counts_[2] != 1)) return 0;
  return counts_[0] * counts_[1] * counts_[2];
}

void Grid::generate(GeneratorContext& ctx) const {
  if (ctx.dimension() == 3 && given_ == 2) {
    throw ParamError("/counts", "'counts' has two entries but the scene is 3D: write [nx, ny, nz]");
  }
  if (ctx.dimension() == 2 && counts_[2] != 1) {
    throw ParamError("/counts", "'counts' asks for " + std::to_string(counts_[2]) +
                                    " layers along z, but the scene is 2D: write [nx, ny] (or nz = 1)");
  }
  const auto [nx, ny, nz] = counts_;
  GeneratorContext::Variables vars = {{"i", 0.0}, {"j", 0.0}, {"k", 0.0}, {"n", 0.0}};
  long long n = 0;
  for (long long k = 0; k < nz; ++k) {
    for (long long j = 0; j < ny; ++j) {
      for (long long i = 0; i < nx; ++i, ++n) {
        const Vector3r node(static_cast<Real>(i), static_cast<Real>(j), static_cast<Real>(k));
        vars[0].second = static_cast<double>(i);
        vars[1].second = static_cast<double>(j);
        vars[2].second = static_cast<double>(k);
        vars[3].second = static_cast<double>(n);
        ctx.emit(origin_ + node.cwiseProduct(spacing_), vars);
      }
    }
  }
}

}  // namespace sudodem
