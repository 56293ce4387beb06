#include <hdf5.h>

#include "engine/core/errors.hpp"
#include "io/h5_util.hpp"
#include "io/post_results.hpp"

namespace floatsweep::io {

namespace {

/// The group at `dir` below `root` (at `where`), created with its parents where missing.
h5::Group ensure_path(const std::string& file, hid_t root, const std::string& where,
                      const std::vector<std::string>& parts) {
  h5::Group g{H5Gopen2(root, ".", H5P_DEFAULT)};
  std::string at = where;
  for (const std::string& part : parts) {
    at += "/" + part;
    if (h5::object_type(file, g.get(), part, at) == H5I_GROUP) {
      g = h5::open_group(file, g.get(), part, at);
    } else {
      g = h5::create_group(file, g.get(), part, at);
    }
  }
  return g;
}

std::vector<std::string> split(const std::string& file, const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? slash : slash - start);
    if (part.empty() || part == "." || part == "..")
      throw core::FileError(file, "bad post/ path '" + path + "'");
    parts.push_back(part);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

void write_group(const std::string& file, hid_t root, const PostGroup& group) {
  h5::Group parent{h5::check_id(H5Gopen2(root, group.parent.c_str(), H5P_DEFAULT), file,
                                "cannot open " + group.parent)};
  const std::string post_where = group.parent + "/post";
  h5::Group post_parent = h5::object_type(file, parent.get(), "post", post_where) == H5I_GROUP
                              ? h5::open_group(file, parent.get(), "post", post_where)
                              : h5::create_group(file, parent.get(), "post", post_where);
  if (group.section.empty() || group.section.find('/') != std::string::npos)
    throw core::FileError(file, "bad post/ section '" + group.section + "'");
  const char* section = group.section.c_str();
  if (h5::check_tri(H5Lexists(post_parent.get(), section, H5P_DEFAULT), file,
                    "cannot look up " + post_where + "/" + group.section)) {
    h5::check(H5Ldelete(post_parent.get(), section, H5P_DEFAULT), file,
              "cannot remove the old " + post_where + "/" + group.section);
  }
  const std::string where = post_where + "/" + group.section;
  h5::Group post = h5::create_group(file, post_parent.get(), group.section, where);
  for (const auto& [name, value] : group.attributes)
    h5::write_string_attribute(file, post.get(), where, name.c_str(), value);
  for (const PostNumbers& n : group.numbers) {
    std::vector<std::string> parts = split(file, n.path);
    const std::string leaf = parts.back();
    parts.pop_back();
    h5::Group g = ensure_path(file, post.get(), where, parts);
    const std::vector<hsize_t> dims =
        n.scalar ? std::vector<hsize_t>{} : std::vector<hsize_t>{n.values.size()};
    if (n.scalar && n.values.size() != 1)
      throw core::FileError(file, "post/" + n.path + ": a scalar holds one value");
    h5::write_doubles(file, g.get(), leaf, where + "/" + n.path, n.values, dims, n.units);
  }
  for (const PostText& t : group.texts) {
    std::vector<std::string> parts = split(file, t.path);
    const std::string leaf = parts.back();
    parts.pop_back();
    h5::Group g = ensure_path(file, post.get(), where, parts);
    h5::write_strings(file, g.get(), leaf, where + "/" + t.path, {t.value}, true);
  }
}

}  // namespace

void write_post_groups(const std::string& path, const std::vector<PostGroup>& groups) {
  h5::update_file_atomically(path, [&](hid_t file) {
    for (const PostGroup& g : groups) write_group(path, file, g);
  });
}

}  // namespace floatsweep::io
