#pragma once
// Checks on text read from users' files, so that a bad byte is reported where it is instead of
// breaking a JSON writer, an SVG or a terminal later.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ptdoe::stats {

struct TextPosition {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in bytes
  std::size_t offset = 0;  // from the start of the text
};

// Where the first byte that is not well-formed UTF-8 lies (overlong forms, surrogates and code
// points above U+10FFFF are not), or nothing when all of `text` is UTF-8.
std::optional<TextPosition> first_invalid_utf8(std::string_view text);

// "byte 0xFF is not UTF-8 text (save the file as UTF-8)" for an error message.
std::string describe_invalid_utf8(std::string_view text, const TextPosition& where);

// Writes `text` to `path` whole or not at all: into a temporary file beside it, flushed, then
// renamed over `path`, so that a failure (a full disk, an exception while the text was made, a
// kill) never leaves a half-written or empty file where a good one was expected. Throws
// std::runtime_error naming the file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace ptdoe::stats
