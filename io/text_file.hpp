#pragma once
// Whole-file text input.

#include <string>

namespace floatsweep::io {

/// The bytes of a file as text. Throws core::FileError (with the reason) when the path is
/// missing, is a directory, or cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace floatsweep::io
