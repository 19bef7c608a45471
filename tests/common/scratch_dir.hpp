// A test's scratch directory, in one place for every GoogleTest binary.
//
// scratch_dir(name) is a fresh, empty directory unique to this process and name, so parallel
// ctest processes and two build trees never collide. Every directory made during a test is
// removed when the test ends passed; a failed test keeps its directories (their paths printed),
// so the evidence of the failure survives for debugging.
#pragma once

#include <filesystem>
#include <string>

namespace mppi::testing_support {

std::filesystem::path scratch_dir(const std::string& name);

// The running test's scratch directory "files" (made on its first use), and a path in it.
std::filesystem::path scratch_files_dir();
std::string scratch_file(const std::string& file);

}  // namespace mppi::testing_support
