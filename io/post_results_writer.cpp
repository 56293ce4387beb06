#include <hdf5.h>

#include <cstdint>
#include <map>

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

/// The `long_name` of a post/ dataset, by its leaf name ("" when it has none).
std::string long_name(const std::string& leaf) {
  static const std::map<std::string, std::string> names = {
      {"duration", "duration of the record counted"},
      {"cycles", "rainflow cycles (half cycles count 0.5)"},
      {"damage", "Miner damage"},
      {"life_years", "fatigue life"},
      {"reference", "reference of the curve (breaking strength or nominal area)"},
      {"range_lower", "lower edge of the histogram bin"},
      {"range_upper", "upper edge of the histogram bin"},
      {"range_cycles", "rainflow cycles in the histogram bin"},
      {"curve", "fatigue curve"},
      {"standard", "standard and edition of the curve"},
      {"max", "maximum of the record"},
      {"rayleigh_mpm", "Rayleigh most probable maximum"},
      {"weibull_shape", "shape of the Weibull fit of the peaks"},
      {"weibull_scale", "scale of the Weibull fit of the peaks"},
      {"mpm", "most probable maximum"},
      {"upcrossings", "zero-up-crossings of the mean"},
      {"mbl", "minimum breaking load"},
      {"utilisation", "extreme tension over the minimum breaking load"},
      {"pass", "utilisation times the safety factor at most 1 (1) or not (0)"},
      {"weighting", "how the cases are weighted"},
      {"weight", "weight of the case"},
      {"cases", "the cases"},
      {"gumbel_location", "location of the Gumbel fit of the per-seed maxima"},
      {"gumbel_scale", "scale of the Gumbel fit of the per-seed maxima"},
      {"expected_maximum", "expected maximum of the Gumbel fit"},
      {"non_exceedance_maximum", "maximum at the non-exceedance probability"},
      {"non_exceedance", "non-exceedance probability"},
      {"parameters", "the parameters the seeds share"},
      {"range", "range at the centre of the histogram bin"},
      {"case", "case id"}};
  const auto it = names.find(leaf);
  return it == names.end() ? std::string() : it->second;
}

void write_long_name(const std::string& file, hid_t object, const std::string& where,
                     const std::string& leaf) {
  const std::string text = long_name(leaf);
  if (!text.empty()) h5::write_string_attribute(file, object, where, "long_name", text);
}

std::string parent_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string leaf_of(const std::string& path) {
  return path.substr(path.rfind('/') + 1);
}

const PostNumbers* find_numbers(const PostGroup& group, const std::string& path) {
  for (const PostNumbers& n : group.numbers) {
    if (n.path == path && !n.scalar) return &n;
  }
  return nullptr;
}

/// "a, b, c" -> {a, b, c}: case ids never hold ", ".
std::vector<std::string> split_list(const std::string& joined) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (!joined.empty()) {
    const std::size_t comma = joined.find(", ", start);
    out.push_back(joined.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  return out;
}

/// Gives each 1-D dataset of `group` a dimension, so that netCDF readers (xarray) open
/// post/ as they open the rest of the file: the rainflow histogram's bins get `range` (the
/// bins' centres, beside range_lower and range_upper), a per-case list `case` (the ids of
/// the text `cases` beside it), anything else `<name>_index` (0, 1, ...).
void attach_dimensions(const std::string& file, hid_t post, const std::string& where,
                       const PostGroup& group) {
  std::map<std::string, hid_t> scales;  // dataset path below post -> its coordinate
  std::vector<h5::Dataset> created;
  for (const PostNumbers& n : group.numbers) {
    if (n.scalar) continue;
    const std::string dir = parent_of(n.path);
    const std::string in = dir.empty() ? where : where + "/" + dir;
    h5::Group g{h5::check_id(H5Gopen2(post, dir.empty() ? "." : dir.c_str(), H5P_DEFAULT), file,
                             "cannot open " + in)};
    const std::string prefix = dir.empty() ? "" : dir + "/";
    const PostNumbers* lower = find_numbers(group, prefix + "range_lower");
    const PostNumbers* upper = find_numbers(group, prefix + "range_upper");
    std::vector<std::string> ids;
    for (const PostText& t : group.texts) {
      if (t.path == prefix + "cases") ids = split_list(t.value);
    }
    const std::size_t size = n.values.size();
    std::string name;
    if (leaf_of(n.path).rfind("range_", 0) == 0 && lower && upper && lower->values.size() == size &&
        upper->values.size() == size) {
      name = "range";
    } else if (ids.size() == size) {
      name = "case";
    } else {
      name = leaf_of(n.path) + "_index";
    }
    const std::string key = prefix + name;
    if (!scales.count(key)) {
      const std::string at = in + "/" + name;
      if (h5::object_type(file, g.get(), name, at) != H5I_BADID)
        throw core::FileError(file, "post/ coordinate " + at + " clashes with a dataset");
      h5::Dataset scale;
      if (name == "range") {
        std::vector<double> centres(size);
        for (std::size_t i = 0; i < size; ++i)
          centres[i] = 0.5 * (lower->values[i] + upper->values[i]);
        scale = h5::write_doubles(file, g.get(), name, at, centres, {size}, lower->units);
      } else if (name == "case") {
        scale = h5::write_strings(file, g.get(), name, at, ids);
      } else {
        std::vector<std::int64_t> index(size);
        for (std::size_t i = 0; i < size; ++i) index[i] = static_cast<std::int64_t>(i);
        scale = h5::write_int64s(file, g.get(), name, at, index, "1");
      }
      h5::write_string_attribute(
          file, scale.get(), at, "long_name",
          name == "range" || name == "case" ? long_name(name) : "index of " + leaf_of(n.path));
      h5::make_scale(file, scale.get(), at, name);
      scales[key] = scale.get();
      created.push_back(std::move(scale));
    }
    h5::Dataset d = h5::open_dataset(file, g.get(), leaf_of(n.path), where + "/" + n.path);
    h5::attach_scale(file, d.get(), scales[key], 0, where + "/" + n.path);
  }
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
    h5::Dataset d =
        h5::write_doubles(file, g.get(), leaf, where + "/" + n.path, n.values, dims, n.units);
    write_long_name(file, d.get(), where + "/" + n.path, leaf);
  }
  for (const PostText& t : group.texts) {
    std::vector<std::string> parts = split(file, t.path);
    const std::string leaf = parts.back();
    parts.pop_back();
    h5::Group g = ensure_path(file, post.get(), where, parts);
    h5::Dataset d = h5::write_strings(file, g.get(), leaf, where + "/" + t.path, {t.value}, true);
    write_long_name(file, d.get(), where + "/" + t.path, leaf);
  }
  attach_dimensions(file, post.get(), where, group);
}

}  // namespace

void write_post_groups(const std::string& path, const std::vector<PostGroup>& groups) {
  h5::update_file_atomically(path, [&](hid_t file) {
    for (const PostGroup& g : groups) write_group(path, file, g);
  });
}

}  // namespace floatsweep::io
