#pragma once
// The `post/` groups that `floatsweep post` writes into a results file: one below a case
// (/cases/<id>/post) or below a campaign's table (/campaign/post), a section per command
// (post/fatigue, post/extremes). Re-running a command replaces its section; nothing else
// in the file changes (docs/usage.md, "Post-processing").

#include <string>
#include <utility>
#include <vector>

namespace floatsweep::io {

/// A float64 dataset below post/<section>/: `path` relative to it ("lines/a/tension_a/damage",
/// the parts groups), scalar or 1-D, with a `units` attribute.
struct PostNumbers {
  std::string path;
  std::vector<double> values;
  bool scalar = true;
  std::string units;
};

/// A scalar string dataset below post/<section>/ (a curve's name, its standard).
struct PostText {
  std::string path;
  std::string value;
};

struct PostGroup {
  std::string parent;   ///< "/cases/<id>" or "/campaign": it must exist
  std::string section;  ///< "fatigue" or "extremes": post/<section> is replaced whole
  std::vector<PostNumbers> numbers;
  std::vector<PostText> texts;
  /// String attributes of post/<section> (what was run: the curve file, the options).
  std::vector<std::pair<std::string, std::string>> attributes;
};

/// Replaces post/<section> below each group's parent in results file PATH (creating post/
/// where missing; other sections stay), all in one
/// crash-safe update (h5::update_file_atomically): a reader sees the old groups or the new
/// ones, never a part. Throws core::FileError naming PATH.
void write_post_groups(const std::string& path, const std::vector<PostGroup>& groups);

}  // namespace floatsweep::io
