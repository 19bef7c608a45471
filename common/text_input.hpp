// Reading untrusted text files: a bounded whole-file read, and short excerpts for error messages.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mppi {

struct TextRead {
  std::string text;   // the file's bytes, when error is empty
  std::string error;  // e.g. "cannot open", "cannot open: is a directory", "file too large (...)"
};

// Reads all of `path`, refusing more than `max_bytes`. The bound holds for devices and pipes
// too (/dev/zero), where the size is unknown, so no input can exhaust memory or never end.
// Returns the reason instead of throwing, so each format words its own "<file>:<line>:" error.
TextRead read_text_file(const std::string& path, std::size_t max_bytes);

// `text` in single quotes for a one-line message: cut to `max_chars` ("..." appended) so a
// megabyte-long word cannot flood the terminal. Callers check for non-text bytes first.
std::string quoted_excerpt(std::string_view text, std::size_t max_chars = 40);

}  // namespace mppi
