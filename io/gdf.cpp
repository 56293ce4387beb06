#include "io/gdf.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/core/errors.hpp"
#include "io/atomic_text.hpp"
#include "io/text_file.hpp"

namespace floatsweep::io {

namespace {

struct Token {
  std::string text;
  int line = 0, column = 0;
};

// Every whitespace-separated token of the lines from `first` (1-based) on, with its place.
std::vector<Token> tokens(const std::vector<std::string>& lines, std::size_t first) {
  std::vector<Token> out;
  for (std::size_t i = first - 1; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    std::size_t k = 0;
    while (k < l.size()) {
      while (k < l.size() && std::isspace(static_cast<unsigned char>(l[k]))) ++k;
      const std::size_t start = k;
      while (k < l.size() && !std::isspace(static_cast<unsigned char>(l[k]))) ++k;
      if (k > start) out.push_back({l.substr(start, k - start), int(i + 1), int(start + 1)});
    }
  }
  return out;
}

double number(const std::string& path, const Token& t, const std::string& what) {
  const char* s = t.text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    throw core::InputError({path, t.line, t.column, what}, "a number (" + what + ")",
                           "'" + t.text + "'");
  return x;
}

}  // namespace

GdfFile read_gdf(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
  }
  auto line_tokens = [&](std::size_t n, std::size_t count, const std::string& what) {
    if (lines.size() < n)
      throw core::InputError({path, int(n), 1, what}, what + " on line " + std::to_string(n),
                             "the end of the file");
    std::vector<Token> t;
    for (const Token& x : tokens({lines[n - 1]}, 1)) t.push_back({x.text, int(n), x.column});
    if (t.size() < count)
      throw core::InputError({path, int(n), 1, what}, what,
                             std::to_string(t.size()) + " value(s) on line " + std::to_string(n));
    return t;
  };
  GdfFile g;
  if (lines.empty())
    throw core::InputError({path, 1, 1, "header"},
                           "a GDF file (header, ULEN GRAV, ISX ISY, "
                           "NPAN, panels)",
                           "an empty file");
  g.header = lines[0];
  const auto l2 = line_tokens(2, 2, "ULEN GRAV");
  g.ulen_m = number(path, l2[0], "ULEN");
  g.gravity_m_s2 = number(path, l2[1], "GRAV");
  if (!(g.ulen_m > 0))
    throw core::InputError({path, 2, l2[0].column, "ULEN"}, "ULEN > 0 (m)", "'" + l2[0].text + "'");
  const auto l3 = line_tokens(3, 2, "ISX ISY");
  const double isx = number(path, l3[0], "ISX"), isy = number(path, l3[1], "ISY");
  for (const auto& [v, t] : {std::pair{isx, l3[0]}, std::pair{isy, l3[1]}})
    if (v != 0 && v != 1)
      throw core::InputError({path, 3, t.column, "ISX ISY"}, "0 or 1", "'" + t.text + "'");
  const auto l4 = line_tokens(4, 1, "NPAN");
  const double npan_x = number(path, l4[0], "NPAN");
  if (!(npan_x >= 1 && npan_x == std::floor(npan_x) && npan_x < 1e8))
    throw core::InputError({path, 4, l4[0].column, "NPAN"}, "a panel count >= 1",
                           "'" + l4[0].text + "'");
  const int npan = int(npan_x);
  const std::vector<Token> t = tokens(lines, 5);
  if (t.size() < std::size_t(12) * npan) {
    const int line = t.empty() ? 5 : t.back().line;
    throw core::InputError(
        {path, line, 1, "panels"}, std::to_string(npan) + " panels of 4 vertices (NPAN, line 4)",
        std::to_string(t.size() / 12) + " whole panels before the end of the file");
  }
  if (t.size() > std::size_t(12) * npan) {
    const Token& extra = t[std::size_t(12) * npan];
    throw core::InputError({path, extra.line, extra.column, "panels"},
                           std::to_string(npan) + " panels (NPAN, line 4) and nothing after them",
                           "more values: '" + extra.text + "'");
  }
  engine::panel::Mesh half;
  for (int p = 0; p < npan; ++p) {
    engine::panel::PanelIndices ix{};
    for (int k = 0; k < 4; ++k) {
      core::Vec3 x;
      for (int c = 0; c < 3; ++c)
        x(c) = number(path, t[std::size_t(12 * p + 3 * k + c)],
                      "panel " + std::to_string(p + 1) + " vertex " + std::to_string(k + 1));
      ix[std::size_t(k)] = static_cast<int>(half.vertices.size());
      half.vertices.push_back(x);
    }
    half.panels.push_back(ix);
  }
  // expand the symmetry planes: a mirror image runs the other way round
  engine::panel::Mesh whole = half;
  auto mirror = [](engine::panel::Mesh& m, int axis) {
    engine::panel::Mesh img = m;
    for (auto& v : img.vertices) v(axis) = -v(axis);
    for (auto& ix : img.panels) std::swap(ix[1], ix[3]);
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), img.vertices.begin(), img.vertices.end());
    for (auto ix : img.panels) {
      for (int& i : ix) i += base;
      m.panels.push_back(ix);
    }
  };
  if (isx == 1) mirror(whole, 0);
  if (isy == 1) mirror(whole, 1);
  whole.bodies = {{0, whole.size()}};
  g.mesh = std::move(whole);
  return g;
}

void write_gdf(const std::string& path, const engine::panel::Mesh& mesh, const std::string& header,
               double ulen_m, double gravity_m_s2) {
  std::string text = header + '\n';
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.10g %.10g   ULEN GRAV\n0 0   ISX ISY\n%d   NPAN\n", ulen_m,
                gravity_m_s2, mesh.size());
  text += buf;
  for (int p = 0; p < mesh.size(); ++p) {
    for (const auto& x : mesh.corners(p)) {
      std::snprintf(buf, sizeof buf, "%.12g %.12g %.12g\n", x.x(), x.y(), x.z());
      text += buf;
    }
  }
  write_text_atomically(path, text);
}

}  // namespace floatsweep::io
