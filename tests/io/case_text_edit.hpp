#pragma once
// Test helpers for the case reader's tests: a case text with one place changed, the line of
// a piece of it, and the InputError its parsing throws.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine/core/errors.hpp"
#include "io/case_reader.hpp"

namespace floatsweep::testing {

/// `text` with the first `from` replaced by `to` (a test failure if `from` is not in it).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test set-up: '" << from << "' not in the case";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// 1-based line of the first line containing `needle`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// The InputError that parsing `text` as case.yaml (relative paths from `dir`) throws.
inline core::InputError case_error_of(const std::string& text, const std::string& dir = ".") {
  try {
    io::parse_case(text, "case.yaml", dir);
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return core::InputError({}, "", "");
}

}  // namespace floatsweep::testing
