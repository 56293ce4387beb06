#include "scheduler/campaign/case_id.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "io/yaml_access.hpp"

namespace floatsweep::scheduler {

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string case_id_from_name(const std::string& name) {
  std::string id = name;
  for (char& ch : id) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!ok) ch = '-';
  }
  return id.empty() ? std::string("case") : id;
}

std::string canonical_number(double value) {
  constexpr double kExact = 9007199254740992.0;  // 2^53: every whole double below is exact
  if (value == std::floor(value) && std::fabs(value) < kExact)
    return std::to_string(static_cast<long long>(value));
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

namespace {

bool is_quoted(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

// A plain integer, all digits kept ("+7" and "007" are 7).
std::optional<long long> plain_integer(const std::string& text) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  long long out = 0;
  const auto [ptr, ec] = std::from_chars(first, last, out, 10);
  if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
  return out;
}

}  // namespace

std::optional<double> numeric_value(const YAML::Node& value) {
  if (!value.IsScalar() || is_quoted(value)) return std::nullopt;
  double x = 0.0;
  if (!io::parse_number(value.Scalar(), x)) return std::nullopt;
  return x;
}

std::string canonical_value(const YAML::Node& value) {
  if (!value.IsDefined() || value.IsNull()) return "null";
  if (value.IsScalar()) {
    const std::string& text = value.Scalar();
    if (is_quoted(value)) {
      double x = 0.0;
      return io::parse_number(text, x) ? "\"" + text + "\"" : text;
    }
    if (const auto i = plain_integer(text)) return std::to_string(*i);
    if (const auto x = numeric_value(value)) return canonical_number(*x);
    return text;
  }
  std::string out;
  const bool map = value.IsMap();
  out += map ? "{" : "[";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out += ", ";
    first = false;
    if (map)
      out += canonical_value(it->first) + ": " + canonical_value(it->second);
    else
      out += canonical_value(*it);
  }
  out += map ? "}" : "]";
  return out;
}

std::string case_id(const std::map<std::string, std::string>& parameters) {
  std::string text;
  for (const auto& [name, value] : parameters) text += name + "=" + value + "\n";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%012llx", static_cast<unsigned long long>(fnv1a64(text) >> 16));
  return std::string("c-") + buf;
}

std::uint64_t case_seed(const std::string& campaign_name, const std::string& case_id) {
  std::uint64_t z = fnv1a64(campaign_name + "/" + case_id) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return (z ^ (z >> 31)) >> 1;
}

}  // namespace floatsweep::scheduler
