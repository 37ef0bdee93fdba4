// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sudodem/Scene.hpp"

namespace sudodem {

/// Adds the forces and torques of the real contacts to their bodies, each body summing its
/// contacts in contact (container) order: the same additions in the same order as one pass
/// over the contacts, hence the same bits, for any thread count.
///
/// In parallel the contacts are split into as many consecutive chunks as there are threads.
/// A body whose contacts all lie in one chunk is summed by that chunk's thread as it goes,
/// in contact order, like the serial pass; no other thread touches it. A body with
/// contacts in several chunks (few, when the contacts are ordered by body, as
/// ContactContainer::sortByBodies leaves them) gets its contacts' forces through records
/// written by the threads that ran them, which it sums after the loop, in contact order.
/// The layout (who owns which body, which contacts write a record) is made again whenever
/// the contact list or the thread count changed.
class ContactGather {
 public:
  /// Before a contact loop split into `chunks` chunks: lays the gather out again if the
  /// contact list changed. False: run the loop serially (more contacts than 32-bit entries hold).
  bool prepare(const Scene& scene, int chunks);
  int chunks() const { return chunks_; }
  std::size_t chunkBegin(int chunk) const { return bounds_[static_cast<std::size_t>(chunk)]; }
  /// After a parallel loop: the seconds each chunk's contacts took (chunks() values). The
  /// chunks start equal in contacts, but contacts differ in cost (touching or not, a wall,
  /// an aspherical pair), so one thread would wait for the other at the barrier. Every eight
  /// loops, when the slowest chunk's fastest loop took more than 3 % above the mean, the
  /// boundaries move towards equal shares of that cost (taken as even within each chunk),
  /// and the layout is made again at the next prepare(). Results do not depend on the
  /// boundaries: only which thread sums which body does.
  void balance(const double* chunkSeconds);
  /// After contact k's law, by the thread running k's chunk, contacts in order.
  void add(Scene& scene, std::size_t k, const Contact& c) {
    const std::uint32_t plan = plan_[k];
    if (!c.isReal()) {
      if ((plan & kSlotMask) != kNoRecord) records_[plan & kSlotMask].live = 0;
      return;
    }
    const IPhys& p = *c.phys;
    if ((plan & kOwns1) != 0) {
      const auto i1 = static_cast<std::size_t>(c.id1);
      scene.bodies.force[i1] += p.force;
      scene.bodies.torque[i1] += p.torque1;
    }
    if ((plan & kOwns2) != 0) {
      const auto i2 = static_cast<std::size_t>(c.id2);
      scene.bodies.force[i2] -= p.force;
      scene.bodies.torque[i2] += p.torque2;
    }
    if ((plan & kSlotMask) != kNoRecord) {
      Record& r = records_[plan & kSlotMask];
      r.force = p.force;
      r.torque1 = p.torque1;
      r.torque2 = p.torque2;
      r.live = 1;
    }
  }
  /// After every chunk's loop, called by every thread of the parallel region (a work-shared
  /// loop): the bodies in several chunks sum their records.
  void addShared(Scene& scene) const;
  /// Adds one real contact's force and torques to its two bodies: a step of the serial
  /// pass, in the order every path of the gather follows.
  static void add(Scene& scene, const Contact& c) {
    const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
    const IPhys& p = *c.phys;
    scene.bodies.force[i1] += p.force;
    scene.bodies.force[i2] -= p.force;
    scene.bodies.torque[i1] += p.torque1;
    scene.bodies.torque[i2] += p.torque2;
  }

 private:
  struct Record {
    Vector3r force, torque1, torque2;
    std::uint8_t live = 0;
  };
  // plan_[k]: whether k's thread adds to body 1 / body 2 itself, and k's record (if any).
  static constexpr std::uint32_t kOwns1 = 1U << 31;
  static constexpr std::uint32_t kOwns2 = 1U << 30;
  static constexpr std::uint32_t kSlotMask = kOwns2 - 1;
  static constexpr std::uint32_t kNoRecord = kSlotMask;
  void rebuild(const Scene& scene, int chunks);
  std::size_t n_ = 0;                ///< contacts when laid out
  std::vector<std::size_t> bounds_;  ///< chunk k: contacts [bounds_[k], bounds_[k + 1])
  std::vector<double> split_;        ///< the boundaries as shares of the contacts (balance's); empty: even
  std::vector<double> seconds_;      ///< per chunk, its fastest loop of the current window
  int loops_ = 0;                    ///< loops in the current window
  int chunks_ = 0;
  std::size_t bodies_ = 0;
  std::uint64_t version_ = 0;  ///< ContactContainer::version() when laid out
  bool valid_ = false;
  std::vector<std::uint32_t> plan_;         ///< per contact
  std::vector<Record> records_;             ///< per contact with a shared body
  std::vector<std::uint32_t> shared_;       ///< the bodies with contacts in several chunks
  std::vector<std::uint32_t> sharedFirst_;  ///< per shared body, its first entry (one more at the end)
  std::vector<std::uint32_t> entries_;  ///< per shared body, its records in contact order: slot << 1 | (1 if body 2)
};

}  // namespace sudodem
