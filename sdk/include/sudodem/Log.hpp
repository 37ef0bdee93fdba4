// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

/// The log facade plugins use: every message ends up in the kernel's single logger, so
/// plugins never see (or link) the logging library itself.
namespace sudodem::log {

enum class Level { Trace, Debug, Info, Warn, Error };

void write(Level level, std::string_view message);
inline void debug(std::string_view m) { write(Level::Debug, m); }
inline void info(std::string_view m) { write(Level::Info, m); }
inline void warn(std::string_view m) { write(Level::Warn, m); }
inline void error(std::string_view m) { write(Level::Error, m); }

}  // namespace sudodem::log
