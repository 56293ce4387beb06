#pragma once
// The case file (YAML) → model::Case, with all input validation. Every error is a
// core::InputError naming the file, line, column and key path (docs/input-reference.md
// lists every key and check); a case file that cannot be read is a core::FileError.

#include <string>

#include "engine/model/model.hpp"

namespace floatsweep::io {

/// Reads and validates a case file. Relative paths inside it resolve against its folder.
model::Case read_case(const std::string& path);

/// The same from text (tests); `file_label` is used in messages, `base_dir` resolves paths.
model::Case parse_case(const std::string& text, const std::string& file_label,
                       const std::string& base_dir);

}  // namespace floatsweep::io
