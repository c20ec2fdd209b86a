// Structured logging for the host: one line per event, a level, a message and key=value fields.
//
// Lines go to stderr in logfmt (`ts=... level=warn module=fit msg="..." restarts=3`) or, with
// Format::json, one JSON object per line for a journal or a collector. Thread-safe.
//
//   sfc::core::log::warn("module restarted", {{"module", name}, {"restarts", std::to_string(n)}});
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace sfc::core::log {

enum class Level { debug = 0, info = 1, warn = 2, error = 3, off = 4 };
enum class Format { text, json };

using Field = std::pair<std::string_view, std::string>;

void configure(Level threshold, Format format);
Level threshold();
// Parses "debug", "info", "warn", "error", "off"; false when the text is none of them.
bool parse_level(std::string_view text, Level& out);

void write(Level level, std::string_view message, std::initializer_list<Field> fields = {});
inline void debug(std::string_view m, std::initializer_list<Field> f = {}) { write(Level::debug, m, f); }
inline void info(std::string_view m, std::initializer_list<Field> f = {}) { write(Level::info, m, f); }
inline void warn(std::string_view m, std::initializer_list<Field> f = {}) { write(Level::warn, m, f); }
inline void error(std::string_view m, std::initializer_list<Field> f = {}) { write(Level::error, m, f); }

}  // namespace sfc::core::log
