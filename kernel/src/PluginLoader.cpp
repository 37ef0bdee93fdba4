// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/PluginLoader.hpp"

#include <boost/dll/library_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <map>

#include "sudodem/Abi.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/PluginManifest.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Registry.hpp"
#include "sudodem/kernel/Sha256.hpp"

namespace sudodem {

namespace fs = std::filesystem;

namespace {
// Plugins are never unloaded: objects and code they gave the kernel may outlive any loader.
std::vector<boost::dll::shared_library>& keptLibraries() {
  static auto* libs = new std::vector<boost::dll::shared_library>();
  return *libs;
}
}  // namespace

PluginLoader::PluginLoader() = default;
PluginLoader::~PluginLoader() = default;

const PluginRecord* PluginLoader::find(const std::string& name) const {
  for (const auto& r : records_) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

namespace {

std::map<std::string, std::string> splitKey(const std::string& key) {
  std::map<std::string, std::string> out;
  std::size_t start = 0;
  while (start <= key.size()) {
    std::size_t end = key.find(';', start);
    if (end == std::string::npos) end = key.size();
    const std::string item = key.substr(start, end - start);
    const auto eq = item.find('=');
    if (!item.empty()) out[item.substr(0, eq)] = eq == std::string::npos ? "" : item.substr(eq + 1);
    start = end + 1;
  }
  return out;
}

std::string describeKeyMismatch(const std::string& plugin, const std::string& kernel) {
  const auto p = splitKey(plugin), k = splitKey(kernel);
  std::string diff;
  for (const auto& [field, kv] : k) {
    auto it = p.find(field);
    const std::string pv = it == p.end() ? "<missing>" : it->second;
    if (pv != kv) diff += (diff.empty() ? "" : ", ") + field + ": plugin " + pv + ", kernel " + kv;
  }
  for (const auto& [field, pv] : p) {
    if (!k.count(field)) diff += (diff.empty() ? "" : ", ") + field + ": plugin " + pv + ", kernel <missing>";
  }
  return diff.empty() ? "plugin '" + plugin + "', kernel '" + kernel + "'" : diff;
}

std::string fixHint() {
  return "rebuild the plugin against this kernel's SDK headers (plugin ABI " + std::to_string(kernelAbiMajor()) +
         ", built with sudodem_add_plugin()), or remove it from the plugin path";
}

}  // namespace

void PluginLoader::loadFile(const fs::path& file, Registry& registry) {
  const std::string where = file.string();
  auto fail = [&](const std::string& msg) { throw InputError(where, "", msg); };

  std::vector<std::string> symbols;
  try {
    boost::dll::library_info info(file);
    symbols = info.symbols(SUDODEM_MANIFEST_SECTION_NAME);
  } catch (const std::exception& e) {
    fail(std::string("not a loadable shared library (") + e.what() + "); " + fixHint());
  }
  const std::string symbol = SUDODEM_MANIFEST_SYMBOL_NAME;
  if (std::find(symbols.begin(), symbols.end(), symbol) == symbols.end()) {
    fail("is not a SudoDEM plugin: it has no manifest (symbol '" + symbol + "' in section '" +
         SUDODEM_MANIFEST_SECTION_NAME + "'); a plugin declares one with SUDODEM_PLUGIN(...) " +
         "and is built with sudodem_add_plugin()");
  }

  boost::dll::shared_library lib;
  try {
    lib.load(file, boost::dll::load_mode::default_mode);
  } catch (const std::exception& e) {
    fail(std::string("cannot be loaded: ") + e.what());
  }
  const auto& m = lib.get_alias<const SudodemPluginManifest>(symbol);
  if (m.magic != SUDODEM_MANIFEST_MAGIC) fail("has a damaged manifest (wrong magic number); " + fixHint());
  const std::string kernelAbi = std::to_string(kernelAbiMajor()) + "." + std::to_string(kernelAbiMinor());
  const std::string pluginAbi = std::to_string(m.abiMajor) + "." + std::to_string(m.abiMinor);
  if (m.abiMajor != kernelAbiMajor()) {
    fail("was built for plugin ABI " + pluginAbi + ", but this kernel (SudoDEM " + kernelVersion() +
         ") has plugin ABI " + kernelAbi + "; the major versions must be equal; " + fixHint());
  }
  if (m.abiMinor > kernelAbiMinor()) {
    fail("needs plugin ABI " + pluginAbi + ", newer than this kernel's " + kernelAbi + " (SudoDEM " + kernelVersion() +
         "); upgrade SudoDEM or use a plugin built for ABI " + kernelAbi);
  }
  if (m.size != sizeof(SudodemPluginManifest)) fail("has a manifest of unexpected size; " + fixHint());
  const std::string name = m.name != nullptr ? m.name : "";
  if (name.empty()) fail("has a manifest without a plugin name; " + fixHint());
  if (std::string(m.buildKey) != kernelBuildKey()) {
    fail("plugin '" + name + "' was built with incompatible options (" +
         describeKeyMismatch(m.buildKey, kernelBuildKey()) + "); " + fixHint());
  }
  if (const PluginRecord* prev = find(name)) {
    log::debug("plugin '" + name + "' in " + where + " is shadowed by " + prev->file.string());
    return;
  }

  PluginRecord rec;
  rec.name = name;
  rec.version = m.version;
  rec.vcsId = m.vcsId;
  rec.description = m.description;
  rec.buildKey = m.buildKey;
  rec.abiMajor = m.abiMajor;
  rec.abiMinor = m.abiMinor;
  rec.file = fs::absolute(file);
  rec.sha256 = Sha256::ofFile(file);

  registry.setCurrentPlugin(name);
  auto before = registry.snapshot();
  try {
    m.registerTypes(registry);
  } catch (const std::exception& e) {
    registry.restore(std::move(before));
    registry.setCurrentPlugin("core");
    // Keep the library mapped: the exception object may live in its code.
    keptLibraries().push_back(std::move(lib));
    fail(std::string("its register function failed: ") + e.what());
  } catch (...) {
    registry.restore(std::move(before));
    registry.setCurrentPlugin("core");
    keptLibraries().push_back(std::move(lib));
    fail("its register function threw an unknown exception");
  }
  registry.setCurrentPlugin("core");
  keptLibraries().push_back(std::move(lib));
  records_.push_back(std::move(rec));
}

void PluginLoader::loadDirectories(const std::vector<fs::path>& dirs, Registry& registry,
                                   const std::set<std::string>& only) {
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string fname = entry.path().filename().string();
      if (fname.rfind("libsudodem_", 0) == 0 && entry.path().extension() == ".so") files.push_back(entry.path());
    }
    // Directory order is arbitrary; load order must not be.
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      if (!only.empty()) {
        std::string stem = f.stem().string().substr(std::string("libsudodem_").size());
        if (!only.count(stem)) continue;
      }
      loadFile(f, registry);
    }
  }
}

}  // namespace sudodem
