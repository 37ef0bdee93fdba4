// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Log.hpp"

#include <spdlog/spdlog.h>

namespace sudodem::log {

void write(Level level, std::string_view message) {
  switch (level) {
    case Level::Trace:
      spdlog::trace("{}", message);
      break;
    case Level::Debug:
      spdlog::debug("{}", message);
      break;
    case Level::Info:
      spdlog::info("{}", message);
      break;
    case Level::Warn:
      spdlog::warn("{}", message);
      break;
    case Level::Error:
      spdlog::error("{}", message);
      break;
  }
}

}  // namespace sudodem::log
