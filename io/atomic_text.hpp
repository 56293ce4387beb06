#pragma once
// Whole-file text output that replaces its target atomically.

#include <string>

namespace floatsweep::io {

/// Writes `text` to PATH.part, flushes it and renames it over `path`: a reader sees the old
/// file or the new one, never half of it. Throws core::FileError (with the reason) when the
/// file cannot be written or replaced; the temporary is removed then.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace floatsweep::io
