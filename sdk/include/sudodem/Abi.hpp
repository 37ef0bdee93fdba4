// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

// The plugin ABI version. Major: any incompatible change of these headers (a plugin built
// for another major is refused). Minor: additions (a plugin may need minor <= kernel's).
#define SUDODEM_ABI_MAJOR 10
#define SUDODEM_ABI_MINOR 0

#define SUDODEM_STR_(x) #x
#define SUDODEM_STR(x) SUDODEM_STR_(x)

#ifdef _OPENMP
#define SUDODEM_BUILD_KEY_OMP "omp=1"
#else
#define SUDODEM_BUILD_KEY_OMP "omp=0"
#endif

// What must agree between the kernel and a plugin for objects to cross the boundary:
// compiler family and major version, the libstdc++ string ABI, the Real type, Eigen's
// version and static alignment, and OpenMP.
#define SUDODEM_BUILD_KEY_DEFAULT \
  "compiler=gcc-" SUDODEM_STR(__GNUC__) ";cxx11abi=" SUDODEM_STR(_GLIBCXX_USE_CXX11_ABI)        \
  ";real=double;eigen=" SUDODEM_STR(EIGEN_WORLD_VERSION) "." SUDODEM_STR(EIGEN_MAJOR_VERSION)    \
  "." SUDODEM_STR(EIGEN_MINOR_VERSION) ";eigen-align=" SUDODEM_STR(EIGEN_MAX_STATIC_ALIGN_BYTES) \
  ";" SUDODEM_BUILD_KEY_OMP

#ifndef SUDODEM_BUILD_KEY
#define SUDODEM_BUILD_KEY SUDODEM_BUILD_KEY_DEFAULT
#endif

namespace sudodem {
/// The kernel's own values (compiled into libsudodem_core).
std::uint32_t kernelAbiMajor();
std::uint32_t kernelAbiMinor();
const char* kernelBuildKey();
const char* kernelVersion();
const char* kernelVcsId();
}  // namespace sudodem
