// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Abi.hpp"

#include "sudodem/Component.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/Shape.hpp"

#ifndef SUDODEM_KERNEL_VERSION
#define SUDODEM_KERNEL_VERSION "0.0.0"
#endif
#ifndef SUDODEM_KERNEL_VCS_ID
#define SUDODEM_KERNEL_VCS_ID "unknown"
#endif

namespace sudodem {

std::uint32_t kernelAbiMajor() { return SUDODEM_ABI_MAJOR; }
std::uint32_t kernelAbiMinor() { return SUDODEM_ABI_MINOR; }
const char* kernelBuildKey() { return SUDODEM_BUILD_KEY_DEFAULT; }
const char* kernelVersion() { return SUDODEM_KERNEL_VERSION; }
const char* kernelVcsId() { return SUDODEM_KERNEL_VCS_ID; }

}  // namespace sudodem
