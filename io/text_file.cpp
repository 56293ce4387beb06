#include "io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/errors.hpp"

namespace floatsweep::io {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw core::FileError(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::FileError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw core::FileError(path, "cannot read");
  return text.str();
}

}  // namespace floatsweep::io
