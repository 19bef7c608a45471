#include "tests/common/scratch_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <system_error>
#include <vector>

namespace mppi::testing_support {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path>& made_in_this_test() {
  static std::vector<fs::path> dirs;
  return dirs;
}

fs::path& files_dir() {  // the running test's "files" directory, made on first use
  static fs::path dir;
  return dir;
}

// Removes the running test's directories at its end when it passed; keeps them when it failed.
class ScratchCleanup : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const bool failed = info.result() != nullptr && info.result()->Failed();
    for (const fs::path& d : made_in_this_test()) {
      if (failed) {
        std::fprintf(stderr, "kept the failed test's scratch directory %s\n", d.c_str());
      } else {
        std::error_code ec;  // best effort: a directory a test already removed is fine
        fs::remove_all(d, ec);
      }
    }
    made_in_this_test().clear();
    files_dir().clear();
  }
};

// Appended before main() runs: gtest_main's InitGoogleTest keeps the listeners already added.
const bool kRegistered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleanup);  // gtest owns it
  return true;
}();

}  // namespace

fs::path scratch_dir(const std::string& name) {
  (void)kRegistered;
  const fs::path d = fs::temp_directory_path() / ("mppi_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  made_in_this_test().push_back(d);
  return d;
}

fs::path scratch_files_dir() {
  if (files_dir().empty()) files_dir() = scratch_dir("files");
  return files_dir();
}

std::string scratch_file(const std::string& file) { return (scratch_files_dir() / file).string(); }

}  // namespace mppi::testing_support
