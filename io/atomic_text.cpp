#include "io/atomic_text.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/errors.hpp"

namespace floatsweep::io {

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw core::FileError(path, "cannot be written: " + std::string(std::strerror(errno)));
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw core::FileError(path, "could not be written completely");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw core::FileError(path, "cannot be replaced: " + ec.message());
  }
}

}  // namespace floatsweep::io
