#include "engine/core/errors.hpp"

#include <cmath>
#include <sstream>

namespace floatsweep::core {

std::string format_input_error(const SourceLocation& where, const std::string& expected,
                               const std::string& found) {
  std::ostringstream out;
  out << (where.file.empty() ? std::string("<input>") : where.file);
  if (where.line > 0) {
    out << ':' << where.line;
    if (where.column > 0) out << ':' << where.column;
  }
  out << ": ";
  if (!where.key_path.empty()) out << where.key_path << ": ";
  out << "expected " << expected;
  if (!found.empty()) out << ", found " << found;
  return out.str();
}

InputError::InputError(SourceLocation where, std::string expected, std::string found)
    : Error(format_input_error(where, expected, found)),
      where_(std::move(where)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

FileError::FileError(std::string path, std::string what)
    : Error(path + ": " + what), path_(std::move(path)) {}

namespace {
std::string format_numerical(double time_s, const std::string& component,
                             const std::string& detail) {
  std::ostringstream out;
  out << "numerical failure at t = " << time_s << " s in " << component << ": " << detail;
  return out.str();
}
}  // namespace

NumericalError::NumericalError(double time_s, std::string component, std::string detail)
    : Error(format_numerical(time_s, component, detail)),
      time_s_(time_s),
      component_(std::move(component)),
      detail_(std::move(detail)) {}

}  // namespace floatsweep::core
