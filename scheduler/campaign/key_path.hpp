#pragma once
// Key paths into a case file: `environment.waves.heading`, `connections[hawser].stiffness`,
// `bodies[shuttle].position[0]`, `lines[2].segments[0].length` (docs/campaigns.md).
//
// A part is a mapping key, optionally followed by brackets that select a list item: by its
// `name` (`[hawser]`) or, when the selector is all digits, by 0-based index (`[2]`). So an
// item whose name is all digits can only be reached by its index.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"

namespace floatsweep::scheduler {

/// One step of a key path.
struct KeyPathPart {
  enum class Kind { key, index, name };
  Kind kind = Kind::key;
  std::string key;        ///< the mapping key (key) or the item's name (name)
  std::size_t index = 0;  ///< 0-based list index (index)
};

/// A parsed key path.
struct KeyPath {
  std::string text;  ///< as written
  std::vector<KeyPathPart> parts;
};

/// A key path that is malformed or does not fit the document. `prefix` is the path up to
/// and including the failing part ("bodies[shuttel]"); what() is "PREFIX: DETAIL".
class KeyPathError : public core::Error {
 public:
  KeyPathError(std::string prefix, std::string detail);
  const std::string& prefix() const { return prefix_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string prefix_;
  std::string detail_;
};

/// Parses `text`; throws KeyPathError on a syntax error (empty part, unclosed bracket...).
KeyPath parse_key_path(const std::string& text);

/// Where a key path lands in a document.
struct ResolvedKeyPath {
  /// The path with every `[name]` replaced by its index: the form case-file errors use
  /// (`connections[2].stiffness`).
  std::string index_path;
  /// False when the last part is a key the (existing) parent mapping does not have.
  bool exists = true;
};

/// Follows `path` through `root` without changing it. Every part but the last must exist;
/// the last may be a key missing from its parent mapping (set_value then adds it). Throws
/// KeyPathError naming the missing part: "bodies[shuttel]: no item named 'shuttel' (items:
/// fpso, shuttle)".
ResolvedKeyPath resolve_key_path(const YAML::Node& root, const KeyPath& path);

/// The node at `path` (a handle into `root`), with the rules of resolve_key_path; when the
/// last key is missing, a default-constructed (null) node.
YAML::Node find_value(const YAML::Node& root, const KeyPath& path);

/// Sets the value at `path` to a deep copy of `value`, with the rules of resolve_key_path:
/// an existing value is replaced in place; a key missing from an existing mapping is added
/// at its end (e.g. `environment.waves.seed` when the base case leaves the seed to its
/// default). Call it on a deep copy (YAML::Clone) of a shared document.
void set_value(YAML::Node& root, const KeyPath& path, const YAML::Node& value);

}  // namespace floatsweep::scheduler
