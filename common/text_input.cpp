#include "common/text_input.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace mppi {

TextRead read_text_file(const std::string& path, std::size_t max_bytes) {
  TextRead r;
  std::error_code ec;
  // An ifstream opens a directory without complaint on Linux and then reads nothing.
  if (std::filesystem::is_directory(path, ec)) {
    r.error = "cannot open: is a directory";
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.error = "cannot open";
    return r;
  }
  constexpr std::size_t kChunk = 1 << 16;
  std::string chunk(kChunk, '\0');
  try {  // libstdc++ reports some read failures (EIO) by throwing from the stream buffer
    while (in) {
      in.read(chunk.data(), static_cast<std::streamsize>(kChunk));
      const auto got = static_cast<std::size_t>(in.gcount());
      if (r.text.size() + got > max_bytes) {
        r.text.clear();
        r.error = "file too large (more than " + std::to_string(max_bytes) + " bytes)";
        return r;
      }
      r.text.append(chunk.data(), got);
    }
  } catch (const std::exception& e) {
    r.text.clear();
    r.error = std::string("read error: ") + e.what();
    return r;
  }
  if (in.bad()) {
    r.text.clear();
    r.error = "read error";
  }
  return r;
}

std::string quoted_excerpt(std::string_view text, std::size_t max_chars) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "'" + std::string(...).
  std::string out;
  out.reserve(std::min(text.size(), max_chars) + 5);
  out += '\'';
  out.append(text.substr(0, max_chars));
  if (text.size() > max_chars) out += "...";
  out += '\'';
  return out;
}

}  // namespace mppi
