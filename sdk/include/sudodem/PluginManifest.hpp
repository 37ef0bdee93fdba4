// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

#include "sudodem/Abi.hpp"
#include "sudodem/Registrar.hpp"

/// The manifest: C layout, read by the kernel before any plugin code runs. The first four
/// fields never change, so a kernel can always read a foreign plugin's ABI version.
extern "C" struct SudodemPluginManifest {
  std::uint32_t magic;  ///< SUDODEM_MANIFEST_MAGIC
  std::uint32_t abiMajor;
  std::uint32_t abiMinor;
  std::uint32_t size;  ///< sizeof(SudodemPluginManifest) of the plugin's build
  const char* buildKey;
  const char* name;
  const char* version;
  const char* vcsId;
  const char* description;
  void (*registerTypes)(sudodem::Registrar&);
};

#define SUDODEM_MANIFEST_MAGIC 0x504d4453u /* "SDMP" */
#define SUDODEM_MANIFEST_SYMBOL sudodem_plugin_manifest
#define SUDODEM_MANIFEST_SECTION sudodem
#define SUDODEM_MANIFEST_SYMBOL_NAME "sudodem_plugin_manifest"
#define SUDODEM_MANIFEST_SECTION_NAME "sudodem"
