#pragma once
// Located access to a parsed YAML document: every value read through YamlNode knows its
// file, line, column and key path, so every complaint about it is a core::InputError that
// points at it. Lines and columns are 1-based (yaml-cpp's marks are 0-based).
//
// Messages follow one pattern: `expected` says what would have been accepted (with the
// unit), `found` quotes what the file has ("'-5'", "a list", "a mapping", "nothing").

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/types.hpp"

namespace floatsweep::io {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Parses YAML text (one document). A syntax error becomes an InputError at the parser's
/// line and column (expected "valid YAML", found the parser's message); an empty document
/// gives a null node.
YAML::Node parse_yaml(const std::string& text, const std::string& file_label);

/// The allowed name closest to `found` when it is a plausible typo (small edit distance,
/// case-insensitive), else empty.
std::string closest_name(const std::string& found, const std::vector<std::string>& allowed);

/// "a, b, c".
std::string join_names(const std::vector<std::string>& names);

/// Parses a finite decimal number written plainly ("12", "-0.5", "3.0e6", "+1"); false for
/// anything else, including "inf", "nan" and trailing text. Shared with the CSV reader.
bool parse_number(const std::string& text, double& out);

/// A number as messages print it (6 significant digits, no trailing zeros).
std::string format_number(double value);

/// A YAML node with its file and key path.
class YamlNode {
 public:
  static constexpr long long kIntMax = std::numeric_limits<int>::max();

  /// `key_mark` is where the key naming this node is: used when the value is empty
  /// (`mass:` with nothing after it), whose own mark is wherever the parser stopped.
  YamlNode(YAML::Node node, std::string file, std::string key_path,
           YAML::Mark key_mark = YAML::Mark::null_mark());

  // ------------------------------------------------------------------ where
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// File, 1-based line and column of this node, and its key path.
  core::SourceLocation where() const;
  /// Throws InputError at this node.
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const;
  /// Throws InputError at this node, `found` describing what the node holds.
  [[noreturn]] void fail(const std::string& expected) const;
  /// "'text'" for a scalar (quoted text shown with its quotes), "a list", "a mapping",
  /// "nothing".
  std::string describe() const;

  // ------------------------------------------------------------------ shape
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  const YAML::Node& raw() const { return node_; }
  /// Throws unless a mapping; `what` is the expected text ("a mapping of wave keys").
  const YamlNode& expect_map(const std::string& what = "a mapping") const;
  const YamlNode& expect_list(const std::string& what = "a list") const;

  // ------------------------------------------------------------------ mappings
  bool has(const std::string& key) const;
  /// The value at `key`, or nothing when the key is absent (a mapping is required).
  std::optional<YamlNode> find(const std::string& key) const;
  /// The value at a required key; when absent, fails at this mapping with expected
  /// "key 'KEY' (WHAT)" and found "nothing".
  YamlNode at(const std::string& key, const std::string& what = "") const;
  /// The keys in file order.
  std::vector<std::string> keys() const;
  /// Fails on a key not in `allowed` (expected "one of: ..." with a suggestion when one is
  /// close; `context` is appended, e.g. "(keys of regular waves)"), on a key given twice,
  /// and on a key that is not a plain name. Also fails if this is not a mapping.
  void check_keys(const std::vector<std::string>& allowed, const std::string& context = "") const;
  /// The one key of `options` that is present; fails when none is (expected "one of the
  /// keys ...", found "nothing") or when two are (at the second).
  std::string exactly_one_of(const std::vector<std::string>& options,
                             const std::string& what) const;
  /// Fails at `key` (if present) with expected "no 'KEY' ... WHY".
  void forbid(const std::string& key, const std::string& why) const;
  /// Where a key (not its value) is; for messages about the key itself.
  YamlNode key_node(const std::string& key) const;

  // ------------------------------------------------------------------ lists
  std::size_t size() const;
  /// List item i, key path "path[i]".
  YamlNode item(std::size_t i) const;
  /// All items (fails unless a list).
  std::vector<YamlNode> items(const std::string& what = "a list") const;

  // ------------------------------------------------------------------ this node's value
  /// A finite number. `unit` is shown in messages: "a number (m)".
  double as_number(const std::string& unit = "") const;
  double as_positive(const std::string& unit = "") const;      ///< > 0
  double as_non_negative(const std::string& unit = "") const;  ///< >= 0
  /// lo <= x <= hi.
  double as_number_in(double lo, double hi, const std::string& unit = "") const;
  /// A whole number from min_value to max_value (written without a decimal point). The
  /// default maximum is INT_MAX, so that counts fit an int.
  long long as_integer(long long min_value, const std::string& unit = "",
                       long long max_value = kIntMax) const;
  bool as_bool() const;  ///< true | false
  /// A non-empty scalar.
  std::string as_string(const std::string& what = "a non-empty text") const;
  /// The index of the scalar in `names` (exact match); fails with "one of: ..." otherwise.
  std::size_t as_enum(const std::vector<std::string>& names) const;
  /// A list of exactly n numbers.
  std::vector<double> as_numbers(std::size_t n, const std::string& unit = "") const;
  core::Vec3 as_vec3(const std::string& unit = "") const;
  Vec6 as_vec6(const std::string& unit = "") const;
  /// A list of 6 numbers (the diagonal) or 6 lists of 6 numbers. With
  /// `non_negative_diagonal`, a negative diagonal term fails at that term.
  Mat6 as_matrix6(bool non_negative_diagonal = false) const;
  /// 3 lists of 3 numbers or 6 lists of 6; returns a 3x3 or 6x6 matrix.
  Eigen::MatrixXd as_matrix3_or_6() const;

  // ------------------------------------------------------------------ keyed shortcuts
  // required_*: fail at this mapping when the key is absent; *_or: the default when absent;
  // optional_*: nothing when absent. `unit` appears in both kinds of message.
  double required_number(const std::string& key, const std::string& unit = "") const;
  double number_or(const std::string& key, double fallback, const std::string& unit = "") const;
  double required_positive(const std::string& key, const std::string& unit = "") const;
  double positive_or(const std::string& key, double fallback, const std::string& unit = "") const;
  std::optional<double> optional_positive(const std::string& key,
                                          const std::string& unit = "") const;
  double required_non_negative(const std::string& key, const std::string& unit = "") const;
  double non_negative_or(const std::string& key, double fallback,
                         const std::string& unit = "") const;
  long long required_integer(const std::string& key, long long min_value,
                             const std::string& unit = "") const;
  long long integer_or(const std::string& key, long long fallback, long long min_value,
                       long long max_value = kIntMax) const;
  bool bool_or(const std::string& key, bool fallback) const;
  std::string required_string(const std::string& key, const std::string& what = "") const;
  std::size_t required_enum(const std::string& key, const std::vector<std::string>& names) const;
  std::size_t enum_or(const std::string& key, const std::vector<std::string>& names,
                      std::size_t fallback) const;
  core::Vec3 required_vec3(const std::string& key, const std::string& unit = "") const;
  core::Vec3 vec3_or(const std::string& key, const core::Vec3& fallback,
                     const std::string& unit = "") const;
  Vec6 vec6_or(const std::string& key, const Vec6& fallback, const std::string& unit = "") const;
  Vec6 required_vec6(const std::string& key, const std::string& unit = "") const;
  Mat6 matrix6_or(const std::string& key, const Mat6& fallback,
                  bool non_negative_diagonal = false) const;

 private:
  YamlNode child(const YAML::Node& value, const std::string& key, YAML::Mark key_mark) const;
  std::string scalar_text() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark key_mark_;
};

}  // namespace floatsweep::io
