// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/Registry.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

/// How much memory a scene will need, estimated before it is built, so that a scene too
/// large for the machine is refused as bad input (exit 2) in seconds instead of ending in
/// std::bad_alloc after minutes (docs/user-guide.md, "Input limits"). Two checks:
///   bodies  before loading: the listed bodies and each generator's plannedBodies(), with
///           the generators built (configured) but nothing generated;
///   pairs   after the bodies exist, before any engine is set up: pairs of bodies whose
///           bounds overlap (what the collider will store as contacts), counted on a grid
///           and abandoned once they exceed the budget, so the count costs O(bodies + budget).
class SceneEstimate {
 public:
  /// Memory per body: BodyStore, its shape, the collider's and the integrator's arrays,
  /// with vector growth (measured: docs/user-guide.md, "Input limits").
  static constexpr std::uint64_t kBytesPerBody = 1152;
  /// Memory per pair of overlapping bounds (a potential contact and its index entry) ...
  static constexpr std::uint64_t kBytesPerPair = 160;
  /// ... and in addition per pair that touches (geometry and physics of a real contact).
  static constexpr std::uint64_t kBytesPerTouch = 480;

  /// The memory limit in bytes and what it is (for messages).
  struct Limit {
    std::uint64_t bytes = 0;  ///< 0: no limit
    std::string what;         ///< "--max-memory 4G", "the available memory (MemAvailable ...)"
  };

  /// The memory this process may still use: MemAvailable of /proc/meminfo, lowered by a
  /// cgroup v2 memory.max; nullopt where neither can be read.
  static std::optional<std::uint64_t> availableMemory();
  /// "4G", "512M", "1.5G", "100000" (bytes), "64K", "2T" (powers of 1024; "GB"/"GiB" also
  /// read), or "unlimited"/"0" (no limit: 0). nullopt if the text is none of these.
  static std::optional<std::uint64_t> parseSize(const std::string& text);
  /// "1.5 GiB", "512 MiB", "800 B".
  static std::string formatBytes(double bytes);

  /// The bodies `doc` will make (listed plus generated), without building them; a generator
  /// whose parameters do not check out, or that cannot tell, counts 0 (the loader reports it).
  struct Bodies {
    std::uint64_t count = 0;
    std::string largestPointer;      ///< the generator that makes the most bodies ("" if none)
    std::uint64_t largestCount = 0;  ///< how many it makes
  };
  static Bodies bodies(const nlohmann::json& doc, const Registry& registry);
  /// InputError if the bodies of `doc` alone need more than the limit.
  static void checkBodies(const nlohmann::json& doc, const Registry& registry, const std::string& file,
                          const Limit& limit);

  /// Pairs of bodies with finite bounding spheres whose bounding boxes, enlarged by
  /// `margin` on every side, overlap; `touching` those whose spheres overlap. Counting
  /// stops once `overlapping` exceeds `cap`, or the tests exceed a budget proportional to
  /// the bodies and `cap` (then `complete` is false and the counts are lower bounds).
  struct Pairs {
    std::uint64_t overlapping = 0;
    std::uint64_t touching = 0;
    bool complete = true;
    bool capped = false;  ///< stopped because `overlapping` exceeded the cap
  };
  static Pairs pairs(const Scene& scene, double margin, std::uint64_t cap);
  /// InputError if the built bodies of `sim` and the pairs they form need more than the
  /// limit; the collider's margin is read from the resolved engines' 'verletDist'.
  static void checkPairs(const Simulation& sim, const std::string& file, const Limit& limit);
};

}  // namespace sudodem
