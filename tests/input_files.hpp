#pragma once
// Test helpers for tests of the input readers (WAMIT data sets written by the test, YAML):
// a fresh folder per test under the system temp directory, removed afterwards; writing a
// file; the InputError a reader throws.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/errors.hpp"

namespace floatsweep::testing {

struct TempDir {
  std::filesystem::path path;
  /// The folder is named after `prefix`, the process and the running test.
  explicit TempDir(const std::string& prefix = "floatsweep_wamit_") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           (prefix + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// Writes `text` to `path` (replacing it).
inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// The InputError that f() throws (a test failure, and an empty error, if it throws none).
template <typename F>
core::InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return core::InputError({}, "", "");
}

}  // namespace floatsweep::testing
