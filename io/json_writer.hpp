#pragma once
// A tiny streaming JSON writer: enough for summaries and the `parameters` attribute.
// Output is on one line, separated as Python's json.dumps does: `{"a": 1, "b": [2, 3]}`.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace floatsweep::io {

/// `text` as a JSON string literal, quotes included. Escapes `"`, `\` and control characters
/// (\n, \t ... or \u00XX); passes valid UTF-8 through unchanged and replaces bytes that are not
/// valid UTF-8 with U+FFFD, so the result always parses.
std::string json_quote(std::string_view text);

/// A double as a JSON number: the shortest text that reads back as the same double
/// (e.g. 0.1, -0, 1e+300). NaN and infinities, which JSON cannot hold, become `null`.
std::string json_number(double value);

/// Builds one JSON value. Misuse (a value where a key is due, unbalanced ends, reading str()
/// before the value is complete) throws std::logic_error: it is a programming error.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The next member's name; only inside an object, and then before every value.
  JsonWriter& key(std::string_view name);
  JsonWriter& string(std::string_view text);
  JsonWriter& number(double value);
  JsonWriter& integer(std::int64_t value);
  JsonWriter& boolean(bool value);
  JsonWriter& null();

  /// The finished document.
  const std::string& str() const;

 private:
  enum class Scope { object, array };
  struct Level {
    Scope scope;
    bool empty = true;
    bool key_pending = false;
  };
  void before_value();
  void scalar(std::string_view text);
  void end(Scope scope);

  std::string out_;
  std::vector<Level> levels_;
  bool done_ = false;
};

}  // namespace floatsweep::io
