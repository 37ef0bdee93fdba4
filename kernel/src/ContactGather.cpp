// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ContactGather.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sudodem {

namespace {

constexpr std::int32_t kUnseen = -1;
constexpr std::int32_t kShared = -2;

}  // namespace

bool ContactGather::prepare(const Scene& scene, int chunks) {
  const std::size_t n = scene.contacts.size();
  // Record slots take 30 bits of a plan entry.
  if (n >= kNoRecord || chunks < 1) return false;
  if (!valid_ || n != n_ || chunks != chunks_ || scene.bodies.size() != bodies_ ||
      scene.contacts.version() != version_) {
    rebuild(scene, chunks);
  }
  return true;
}

void ContactGather::rebuild(const Scene& scene, int chunks) {
  const ContactContainer& contacts = scene.contacts;
  n_ = contacts.size();
  chunks_ = chunks;
  bodies_ = scene.bodies.size();
  version_ = contacts.version();
  bounds_.assign(static_cast<std::size_t>(chunks) + 1, 0);
  const bool split = split_.size() == bounds_.size();
  for (int ch = 1; ch <= chunks; ++ch) {
    const auto k = static_cast<std::size_t>(ch);
    bounds_[k] =
        ch == chunks ? n_
        : split ? std::clamp(static_cast<std::size_t>(split_[k] * static_cast<double>(n_) + 0.5), bounds_[k - 1], n_)
                : static_cast<std::size_t>(static_cast<unsigned long long>(n_) * k / static_cast<unsigned>(chunks));
  }
  // The measurements go on across layouts of the same chunk count (the boundaries are shares
  // of the contacts, so a chunk's cost changes little when the list does).
  if (seconds_.size() != static_cast<std::size_t>(chunks)) {
    seconds_.assign(static_cast<std::size_t>(chunks), std::numeric_limits<double>::infinity());
    loops_ = 0;
  }
  // Which chunk owns each body: the only one its contacts are in, or none (shared).
  std::vector<std::int32_t> owner(bodies_, kUnseen);
  for (int ch = 0; ch < chunks; ++ch) {
    const std::size_t end = chunkBegin(ch + 1);
    for (std::size_t k = chunkBegin(ch); k < end; ++k) {
      const Contact& c = contacts[k];
      for (const BodyId id : {c.id1, c.id2}) {
        std::int32_t& o = owner[static_cast<std::size_t>(id)];
        if (o == kUnseen)
          o = ch;
        else if (o != ch)
          o = kShared;
      }
    }
  }
  shared_.clear();
  std::vector<std::uint32_t> sharedIndex(bodies_, 0);
  for (std::size_t i = 0; i < bodies_; ++i) {
    if (owner[i] != kShared) continue;
    sharedIndex[i] = static_cast<std::uint32_t>(shared_.size());
    shared_.push_back(static_cast<std::uint32_t>(i));
  }
  // Records for the contacts of shared bodies, in contact order; entries per shared body.
  plan_.resize(n_);
  sharedFirst_.assign(shared_.size() + 1, 0);
  std::uint32_t slots = 0;
  for (std::size_t k = 0; k < n_; ++k) {
    const Contact& c = contacts[k];
    const bool shared1 = owner[static_cast<std::size_t>(c.id1)] == kShared;
    const bool shared2 = owner[static_cast<std::size_t>(c.id2)] == kShared;
    std::uint32_t plan = (shared1 ? 0 : kOwns1) | (shared2 ? 0 : kOwns2);
    if (shared1 || shared2) {
      plan |= slots++;
      if (shared1) ++sharedFirst_[sharedIndex[static_cast<std::size_t>(c.id1)] + 1];
      if (shared2) ++sharedFirst_[sharedIndex[static_cast<std::size_t>(c.id2)] + 1];
    } else {
      plan |= kNoRecord;
    }
    plan_[k] = plan;
  }
  for (std::size_t s = 0; s < shared_.size(); ++s) sharedFirst_[s + 1] += sharedFirst_[s];
  entries_.resize(sharedFirst_.back());
  std::vector<std::uint32_t> next(sharedFirst_.begin(), sharedFirst_.end() - 1);
  for (std::size_t k = 0; k < n_; ++k) {
    const std::uint32_t plan = plan_[k];
    const std::uint32_t slot = plan & kSlotMask;
    if (slot == kNoRecord) continue;
    const Contact& c = contacts[k];
    if ((plan & kOwns1) == 0) entries_[next[sharedIndex[static_cast<std::size_t>(c.id1)]]++] = slot << 1;
    if ((plan & kOwns2) == 0) entries_[next[sharedIndex[static_cast<std::size_t>(c.id2)]]++] = (slot << 1) | 1U;
  }
  records_.assign(slots, Record{});
  valid_ = true;
}

void ContactGather::balance(const double* chunkSeconds) {
  if (!valid_ || chunks_ < 2 || n_ == 0 || seconds_.size() != static_cast<std::size_t>(chunks_)) return;
  const auto chunks = static_cast<std::size_t>(chunks_);
  // Each chunk's fastest loop of a window: a thread that lost its core for a while (another
  // process, the host) makes one loop slow, not the chunk's cost.
  for (std::size_t ch = 0; ch < chunks; ++ch) seconds_[ch] = std::min(seconds_[ch], chunkSeconds[ch]);
  constexpr int kWindow = 8;
  if (++loops_ < kWindow) return;
  std::vector<double> cost(seconds_);
  std::fill(seconds_.begin(), seconds_.end(), std::numeric_limits<double>::infinity());
  loops_ = 0;
  double total = 0, slowest = 0;
  for (const double t : cost) {
    total += t;
    slowest = std::max(slowest, t);
  }
  if (!(total > 0) || !std::isfinite(total) || slowest <= 1.03 * total / static_cast<double>(chunks)) return;
  // The cost up to contact k, linear within each chunk; boundary j goes halfway towards
  // where it reaches j / chunks of the total (halfway: a step that overshoots does not
  // swing back and forth).
  std::vector<double> next(chunks + 1, 0.0);
  next[chunks] = 1;
  std::size_t ch = 0;
  double before = 0;  // the cost of the chunks before ch
  for (std::size_t j = 1; j < chunks; ++j) {
    const double target = total * static_cast<double>(j) / static_cast<double>(chunks);
    while (ch + 1 < chunks && before + cost[ch] < target) before += cost[ch++];
    const double within = cost[ch] > 0 ? std::clamp((target - before) / cost[ch], 0.0, 1.0) : 0.5;
    const double at = static_cast<double>(bounds_[ch]) + within * static_cast<double>(bounds_[ch + 1] - bounds_[ch]);
    next[j] = 0.5 * (at + static_cast<double>(bounds_[j])) / static_cast<double>(n_);
  }
  split_ = std::move(next);
  valid_ = false;  // laid out again at the next prepare()
}

void ContactGather::addShared(Scene& scene) const {
  auto& f = scene.bodies.force;
  auto& t = scene.bodies.torque;
  const auto count = static_cast<long long>(shared_.size());
#pragma omp for schedule(static)
  for (long long s = 0; s < count; ++s) {
    const auto i = static_cast<std::size_t>(shared_[static_cast<std::size_t>(s)]);
    Vector3r fi = f[i], ti = t[i];
    const std::uint32_t last = sharedFirst_[static_cast<std::size_t>(s) + 1];
    for (std::uint32_t e = sharedFirst_[static_cast<std::size_t>(s)]; e < last; ++e) {
      const std::uint32_t entry = entries_[e];
      const Record& r = records_[entry >> 1];
      if (r.live == 0) continue;
      // As ContactGather::add: body 1 takes +F, body 2 -F (subtracted: the same bits).
      if ((entry & 1U) == 0) {
        fi += r.force;
        ti += r.torque1;
      } else {
        fi -= r.force;
        ti += r.torque2;
      }
    }
    f[i] = fi;
    t[i] = ti;
  }
}

}  // namespace sudodem
