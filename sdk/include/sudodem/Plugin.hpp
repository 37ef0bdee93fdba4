// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Include this in exactly one source file of a plugin and write
//   SUDODEM_PLUGIN("what the plugin provides", registerTypes)
// where registerTypes is `void registerTypes(sudodem::Registrar&)`. sudodem_add_plugin()
// in CMake supplies the plugin's name, version and VCS id.

#include <boost/dll/alias.hpp>
#include <cstdint>

#include "sudodem/PluginManifest.hpp"

#ifndef SUDODEM_PLUGIN_NAME
#error "SUDODEM_PLUGIN_NAME is not defined: build the plugin with sudodem_add_plugin() in CMake"
#endif
#ifndef SUDODEM_PLUGIN_VERSION
#define SUDODEM_PLUGIN_VERSION "0.0.0"
#endif
#ifndef SUDODEM_PLUGIN_VCS_ID
#define SUDODEM_PLUGIN_VCS_ID "unknown"
#endif
#ifndef SUDODEM_PLUGIN_ABI_MAJOR
#define SUDODEM_PLUGIN_ABI_MAJOR SUDODEM_ABI_MAJOR
#endif
#ifndef SUDODEM_PLUGIN_ABI_MINOR
#define SUDODEM_PLUGIN_ABI_MINOR SUDODEM_ABI_MINOR
#endif

#define SUDODEM_PLUGIN(DESCRIPTION, REGISTER_FN)                                                         \
  namespace sudodem_plugin_detail {                                                                      \
  const ::SudodemPluginManifest manifest = {SUDODEM_MANIFEST_MAGIC,                                      \
                                            SUDODEM_PLUGIN_ABI_MAJOR,                                    \
                                            SUDODEM_PLUGIN_ABI_MINOR,                                    \
                                            static_cast<std::uint32_t>(sizeof(::SudodemPluginManifest)), \
                                            SUDODEM_BUILD_KEY,                                           \
                                            SUDODEM_PLUGIN_NAME,                                         \
                                            SUDODEM_PLUGIN_VERSION,                                      \
                                            SUDODEM_PLUGIN_VCS_ID,                                       \
                                            DESCRIPTION,                                                 \
                                            &REGISTER_FN};                                               \
  }                                                                                                      \
  BOOST_DLL_ALIAS_SECTIONED(sudodem_plugin_detail::manifest, SUDODEM_MANIFEST_SYMBOL, SUDODEM_MANIFEST_SECTION)
