#include "scheduler/campaign/key_path.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "io/yaml_access.hpp"

namespace floatsweep::scheduler {

KeyPathError::KeyPathError(std::string prefix, std::string detail)
    : core::Error(prefix.empty() ? detail : prefix + ": " + detail),
      prefix_(std::move(prefix)),
      detail_(std::move(detail)) {}

// ---------------------------------------------------------------- parsing

namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

[[noreturn]] void syntax_error(const std::string& text, const std::string& detail) {
  throw KeyPathError(text, detail);
}

}  // namespace

KeyPath parse_key_path(const std::string& text) {
  KeyPath path;
  path.text = text;
  if (text.empty())
    syntax_error("", "an empty key path (expected e.g. connections[hawser].stiffness)");
  std::size_t i = 0;
  for (;;) {
    std::size_t j = std::min(text.find_first_of(".[]", i), text.size());
    const std::string key = text.substr(i, j - i);
    if (key.empty())
      syntax_error(text, i == 0 ? "a key path starts with a key (e.g. bodies[fpso].mass)"
                                : "an empty key after '" + text.substr(0, i) + "'");
    path.parts.push_back({KeyPathPart::Kind::key, key, 0});
    while (j < text.size() && text[j] == '[') {
      const std::size_t close = text.find(']', j);
      if (close == std::string::npos) syntax_error(text, "'[' without ']'");
      const std::string sel = text.substr(j + 1, close - j - 1);
      if (sel.empty()) syntax_error(text, "empty brackets (give an item's name or index)");
      if (sel.find('[') != std::string::npos) syntax_error(text, "'[' inside brackets");
      KeyPathPart part;
      if (all_digits(sel)) {
        part.kind = KeyPathPart::Kind::index;
        const auto [ptr, ec] = std::from_chars(sel.data(), sel.data() + sel.size(), part.index);
        if (ec != std::errc() || ptr != sel.data() + sel.size())
          syntax_error(text, "index " + sel + " is too large");
      } else {
        part.kind = KeyPathPart::Kind::name;
        part.key = sel;
      }
      path.parts.push_back(part);
      j = close + 1;
    }
    if (j == text.size()) return path;
    if (text[j] != '.')
      syntax_error(text, "unexpected '" + std::string(1, text[j]) + "' after '" +
                             text.substr(0, j) + "' (expected '.', '[' or the end)");
    i = j + 1;
    if (i == text.size()) syntax_error(text, "a key after the final '.'");
  }
}

// ---------------------------------------------------------------- walking a document

namespace {

std::string part_text(const KeyPathPart& p, bool first) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string text;
  switch (p.kind) {
    case KeyPathPart::Kind::key:
      if (!first) text += '.';
      text += p.key;
      break;
    case KeyPathPart::Kind::index:
      text += '[';
      text += std::to_string(p.index);
      text += ']';
      break;
    case KeyPathPart::Kind::name:
      text += '[';
      text += p.key;
      text += ']';
      break;
  }
  return text;
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "empty";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

// "'environment.waves' is a list" (or "the document is ...").
std::string what_is(const std::string& prefix, const YAML::Node& n) {
  return (prefix.empty() ? std::string("the document") : "'" + prefix + "'") + " is " + describe(n);
}

bool find_key(const YAML::Node& map, const std::string& key, YAML::Node& out) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      out.reset(it->second);
      return true;
    }
  }
  return false;
}

std::vector<std::string> keys_of(const YAML::Node& map) {
  std::vector<std::string> out;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar()) out.push_back(it->first.Scalar());
  return out;
}

std::string missing_key(const std::string& key, const YAML::Node& map) {
  const auto keys = keys_of(map);
  std::string detail = "no key '" + key + "' (keys: " + io::join_names(keys) + ")";
  const std::string guess = io::closest_name(key, keys);
  if (!guess.empty()) detail += "; did you mean '" + guess + "'?";
  return detail;
}

std::string item_name(const YAML::Node& item) {
  if (!item.IsMap()) return "";
  YAML::Node name;
  if (!find_key(item, "name", name) || !name.IsScalar()) return "";
  return name.Scalar();
}

// The result of following a path: the last part's parent and, for a list item, its index.
struct Walk {
  YAML::Node parent;
  YAML::Node node;  ///< the value (null when the last key is missing)
  std::size_t last_index = 0;
  ResolvedKeyPath resolved;
};

Walk walk(const YAML::Node& root, const KeyPath& path) {
  if (path.parts.empty()) throw KeyPathError("", "an empty key path");
  Walk w;
  YAML::Node cur;
  cur.reset(root);  // reset, not '=': assigning a yaml-cpp node overwrites what it refers to
  std::string prefix;
  for (std::size_t i = 0; i < path.parts.size(); ++i) {
    const KeyPathPart& p = path.parts[i];
    const bool last = i + 1 == path.parts.size();
    const std::string parent_prefix = prefix;
    prefix += part_text(p, i == 0);
    YAML::Node next;
    std::string& out = w.resolved.index_path;
    switch (p.kind) {
      case KeyPathPart::Kind::key:
        if (!cur.IsMap()) {
          std::string detail = what_is(parent_prefix, cur) + ", not a mapping";
          if (cur.IsSequence()) detail += " (select an item: [NAME] or [INDEX])";
          throw KeyPathError(prefix, detail);
        }
        out += (out.empty() ? "" : ".") + p.key;
        if (!find_key(cur, p.key, next)) {
          if (!last) throw KeyPathError(prefix, missing_key(p.key, cur));
          w.parent.reset(cur);
          w.resolved.exists = false;
          return w;
        }
        break;
      case KeyPathPart::Kind::index: {
        if (!cur.IsSequence())
          throw KeyPathError(prefix, what_is(parent_prefix, cur) + ", not a list");
        if (p.index >= cur.size())
          throw KeyPathError(prefix, "no item " + std::to_string(p.index) + " (the list has " +
                                         std::to_string(cur.size()) + " items, from 0)");
        const YAML::Node& list = cur;
        next.reset(list[p.index]);
        w.last_index = p.index;
        out += '[';
        out += std::to_string(p.index);
        out += ']';
        break;
      }
      case KeyPathPart::Kind::name: {
        if (!cur.IsSequence())
          throw KeyPathError(prefix, what_is(parent_prefix, cur) + ", not a list");
        std::vector<std::string> names;
        bool found = false;
        for (std::size_t k = 0; k < cur.size() && !found; ++k) {
          const YAML::Node& list = cur;
          const YAML::Node item = list[k];
          const std::string name = item_name(item);
          if (name == p.key) {
            next.reset(item);
            w.last_index = k;
            out += '[';
            out += std::to_string(k);
            out += ']';
            found = true;
          } else if (!name.empty()) {
            names.push_back(name);
          }
        }
        if (!found) {
          std::string detail =
              "no item named '" + p.key + "' (items: " +
              (names.empty() ? std::string("none has a name") : io::join_names(names)) + ")";
          const std::string guess = io::closest_name(p.key, names);
          if (!guess.empty()) detail += "; did you mean '" + guess + "'?";
          throw KeyPathError(prefix, detail);
        }
        break;
      }
    }
    w.parent.reset(cur);
    cur.reset(next);
  }
  w.node.reset(cur);
  return w;
}

}  // namespace

ResolvedKeyPath resolve_key_path(const YAML::Node& root, const KeyPath& path) {
  return walk(root, path).resolved;
}

YAML::Node find_value(const YAML::Node& root, const KeyPath& path) {
  return walk(root, path).node;
}

void set_value(YAML::Node& root, const KeyPath& path, const YAML::Node& value) {
  Walk w = walk(root, path);
  const KeyPathPart& last = path.parts.back();
  // operator[] gives a handle to the slot; assigning through it replaces the value in the
  // document (or adds the missing key). The clone keeps the document from aliasing `value`.
  if (last.kind == KeyPathPart::Kind::key)
    w.parent[last.key] = YAML::Clone(value);
  else
    w.parent[w.last_index] = YAML::Clone(value);
}

}  // namespace floatsweep::scheduler
