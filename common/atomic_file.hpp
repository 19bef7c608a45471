// Files are written whole or not at all: a temporary beside the target (named with the process
// id, so parallel writers of one path never share it), then a rename, which POSIX makes atomic.
#pragma once

#include <filesystem>
#include <string_view>

namespace mppi {

// Throws std::runtime_error naming the path on any failure; the target is then untouched.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// write_file_atomic unless the file already holds exactly `content` (so make sees no change);
// returns whether it wrote.
bool write_if_changed(const std::filesystem::path& path, std::string_view content);

}  // namespace mppi
