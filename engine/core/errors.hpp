#pragma once
// Typed errors of FloatSweep. The engine and io throw these; the command line alone turns
// them into messages and exit codes (scheduler/cli/exit_codes.hpp).

#include <stdexcept>
#include <string>

namespace floatsweep::core {

/// Where in an input file something is: 1-based line and column, and the key path
/// (`lines[3].segments[0].type`). line == 0 means "the file as a whole".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;
};

/// Base of every error FloatSweep reports on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: names file, line, column, key path, what was expected and what was found.
class InputError : public Error {
 public:
  InputError(SourceLocation where, std::string expected, std::string found);
  const SourceLocation& where() const { return where_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  SourceLocation where_;
  std::string expected_;
  std::string found_;
};

/// A file that cannot be opened or read (missing CSV, unwritable output).
class FileError : public Error {
 public:
  FileError(std::string path, std::string what);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A numerical failure during an analysis: NaN, Newton not converging, singular system.
/// Names the simulated time and the component (body, DOF, spring) at fault.
class NumericalError : public Error {
 public:
  NumericalError(double time_s, std::string component, std::string detail);
  double time_s() const { return time_s_; }
  const std::string& component() const { return component_; }
  const std::string& detail() const { return detail_; }

 private:
  double time_s_;
  std::string component_;
  std::string detail_;
};

/// Formats "FILE:LINE:COL: KEY: expected E, found F" (the parts that are known).
std::string format_input_error(const SourceLocation& where, const std::string& expected,
                               const std::string& found);

}  // namespace floatsweep::core
