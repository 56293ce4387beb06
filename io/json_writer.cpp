#include "io/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace floatsweep::io {

namespace {

/// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not valid
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) lo = 0xA0;
    if (lead == 0xED) hi = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) lo = 0x90;
    if (lead == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

std::string json_quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      const std::size_t length = utf8_sequence_length(text, i);
      if (length == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
        ++i;
      } else {
        out.append(text.substr(i, length));
        i += length;
      }
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          static constexpr char hex[] = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 0xF];
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
  return out;
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  // Shortest round-trip form; it is always valid JSON ("1e+300", "-0", "0.1").
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void JsonWriter::before_value() {
  if (done_) throw std::logic_error("JsonWriter: value after the document is complete");
  if (levels_.empty()) return;
  Level& level = levels_.back();
  if (level.scope == Scope::object) {
    if (!level.key_pending) throw std::logic_error("JsonWriter: object member without a key");
    level.key_pending = false;
  } else {
    if (!level.empty) out_ += ", ";
    level.empty = false;
  }
}

JsonWriter& JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  levels_.push_back({Scope::object});
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  levels_.push_back({Scope::array});
  return *this;
}

void JsonWriter::end(Scope scope) {
  if (levels_.empty() || levels_.back().scope != scope || levels_.back().key_pending) {
    throw std::logic_error("JsonWriter: unbalanced end of object or array");
  }
  levels_.pop_back();
  out_ += scope == Scope::object ? '}' : ']';
  if (levels_.empty()) done_ = true;
}

JsonWriter& JsonWriter::end_object() {
  end(Scope::object);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  end(Scope::array);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (levels_.empty() || levels_.back().scope != Scope::object || levels_.back().key_pending) {
    throw std::logic_error("JsonWriter: key outside an object or twice in a row");
  }
  Level& level = levels_.back();
  if (!level.empty) out_ += ", ";
  level.empty = false;
  level.key_pending = true;
  out_ += json_quote(name);
  out_ += ": ";
  return *this;
}

void JsonWriter::scalar(std::string_view text) {
  before_value();
  out_ += text;
  if (levels_.empty()) done_ = true;  // a bare scalar is a complete document
}

JsonWriter& JsonWriter::string(std::string_view text) {
  scalar(json_quote(text));
  return *this;
}

JsonWriter& JsonWriter::number(double value) {
  scalar(json_number(value));
  return *this;
}

JsonWriter& JsonWriter::integer(std::int64_t value) {
  scalar(std::to_string(value));
  return *this;
}

JsonWriter& JsonWriter::boolean(bool value) {
  scalar(value ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::null() {
  scalar("null");
  return *this;
}

const std::string& JsonWriter::str() const {
  if (!done_) throw std::logic_error("JsonWriter: document is incomplete");
  return out_;
}

}  // namespace floatsweep::io
