// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Types.hpp"

namespace sudodem::state {

/// Helpers for saveState/loadState. Checkpoints are CBOR, which keeps every double exact,
/// so values written here read back bit for bit. A missing or mistyped key throws
/// std::runtime_error naming the key: the kernel reports it as a damaged checkpoint.

inline void put(nlohmann::json& j, const char* key, const Vector3r& v) { j[key] = {v.x(), v.y(), v.z()}; }
inline void put(nlohmann::json& j, const char* key, const Quaternionr& q) { j[key] = {q.w(), q.x(), q.y(), q.z()}; }
template <class T>
void put(nlohmann::json& j, const char* key, const T& v) {
  j[key] = v;
}

/// Bulk arrays of doubles as one CBOR byte string (native little-endian doubles).
template <class Vec>
nlohmann::json packReals(const std::vector<Vec>& v) {
  static_assert(std::endian::native == std::endian::little, "checkpoints store little-endian doubles");
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  return nlohmann::json::binary(std::vector<std::uint8_t>(p, p + v.size() * sizeof(Vec)));
}
template <class Vec>
void unpackReals(const nlohmann::json& j, const char* key, std::vector<Vec>& v, std::size_t expected) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_binary()) throw std::runtime_error(std::string("missing state array '") + key + "'");
  const auto& bytes = it->get_binary();
  if (bytes.size() != expected * sizeof(Vec))
    throw std::runtime_error(std::string("state array '") + key + "' has " + std::to_string(bytes.size()) +
                             " bytes, expected " + std::to_string(expected * sizeof(Vec)));
  v.resize(expected);
  if (!bytes.empty()) std::memcpy(static_cast<void*>(v.data()), bytes.data(), bytes.size());
}

inline const nlohmann::json& at(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) throw std::runtime_error(std::string("missing state '") + key + "'");
  return *it;
}

inline void get(const nlohmann::json& j, const char* key, Vector3r& v) {
  const auto& a = at(j, key);
  if (!a.is_array() || a.size() != 3) throw std::runtime_error(std::string("state '") + key + "' is not a 3-vector");
  v = Vector3r(a[0].get<Real>(), a[1].get<Real>(), a[2].get<Real>());
}
inline void get(const nlohmann::json& j, const char* key, Quaternionr& q) {
  const auto& a = at(j, key);
  if (!a.is_array() || a.size() != 4) throw std::runtime_error(std::string("state '") + key + "' is not a quaternion");
  q = Quaternionr(a[0].get<Real>(), a[1].get<Real>(), a[2].get<Real>(), a[3].get<Real>());
}
template <class T>
void get(const nlohmann::json& j, const char* key, T& v) {
  try {
    v = at(j, key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(std::string("state '") + key + "' has the wrong type");
  }
}

}  // namespace sudodem::state
