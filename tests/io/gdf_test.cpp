// WAMIT .gdf files (io/gdf.hpp): a generated mesh written and read back gives the same panels
// and hydrostatics; a half body with ISY = 1 expands to the whole one (its volume doubled, the
// mirror's normals still out); malformed files give located errors.
#include "io/gdf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/panel/hydrostatics.hpp"
#include "engine/panel/shapes.hpp"
#include "tests/input_files.hpp"

namespace fs = floatsweep;
namespace pn = fs::engine::panel;

namespace {

TEST(Gdf, WrittenAndReadBackGivesTheSameMesh) {
  fs::testing::TempDir dir("floatsweep_gdf_");
  const auto m = pn::cylinder_mesh(5.0, 10.0, 24);
  const std::string path = (dir.path / "cyl.gdf").string();
  fs::io::write_gdf(path, m, "cylinder r 5 m, draft 10 m");
  const auto g = fs::io::read_gdf(path);
  EXPECT_EQ(g.header, "cylinder r 5 m, draft 10 m");
  ASSERT_EQ(g.mesh.size(), m.size());
  for (int p = 0; p < m.size(); ++p) {
    const auto a = m.corners(p), b = g.mesh.corners(p);
    for (int k = 0; k < 4; ++k) EXPECT_LT((a[k] - b[k]).norm(), 1e-10);
  }
  EXPECT_NEAR(pn::mesh_hydrostatics(g.mesh, 0, g.mesh.size()).volume_m3,
              pn::mesh_hydrostatics(m, 0, m.size()).volume_m3, 1e-8);
}

TEST(Gdf, SymmetryPlaneExpandsToTheWholeBody) {
  fs::testing::TempDir dir("floatsweep_gdf_");
  // the half of a 4 x 2 x 1 m box with y >= 0: bottom, the side y = 1 and the two ends
  const std::string path = (dir.path / "half.gdf").string();
  fs::testing::write_file(path, R"(half box
1.0 9.80665
0 1
4
-2 0 -1   -2 1 -1    2 1 -1    2 0 -1
-2 1 -1   -2 1  0    2 1  0    2 1 -1
 2 0 -1    2 1 -1    2 1  0    2 0  0
-2 0 -1   -2 0  0   -2 1  0   -2 1 -1
)");
  const auto g = fs::io::read_gdf(path);
  ASSERT_EQ(g.mesh.size(), 8);
  const auto h = pn::mesh_hydrostatics(g.mesh, 0, g.mesh.size());
  EXPECT_NEAR(h.volume_m3, 8.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area_m2, 8.0, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), -0.5, 1e-12);
  for (int p = 0; p < g.mesh.size(); ++p) {
    const auto geo = pn::panel_geometry(g.mesh, p);
    // outward from the box's centre (0, 0, -0.5)
    EXPECT_GT(geo.normal.dot(geo.centroid - fs::core::Vec3(0, 0, -0.5)), 0) << p;
  }
}

TEST(Gdf, MalformedFilesGiveLocatedErrors) {
  fs::testing::TempDir dir("floatsweep_gdf_");
  struct Bad {
    const char* text;
    int line;
    const char* key;
  };
  const Bad cases[] = {
      {"", 1, "header"},
      {"h\n1.0\n", 2, "ULEN GRAV"},
      {"h\n-1 9.81\n0 0\n1\n", 2, "ULEN"},
      {"h\n1 9.81\n2 0\n1\n", 3, "ISX ISY"},
      {"h\n1 9.81\n0 0\n0\n", 4, "NPAN"},
      {"h\n1 9.81\n0 0\n2\n0 0 -1 1 0 -1 1 1 -1 0 1 -1\n", 5, "panels"},
      {"h\n1 9.81\n0 0\n1\n0 0 -1 1 0 -1 1 x -1 0 1 -1\n", 5, "panel 1 vertex 3"},
      {"h\n1 9.81\n0 0\n1\n0 0 -1 1 0 -1 1 1 -1 0 1 -1\n7\n", 6, "panels"},
  };
  for (const Bad& b : cases) {
    const std::string path = (dir.path / "bad.gdf").string();
    fs::testing::write_file(path, b.text);
    const auto e = fs::testing::expect_input_error([&] { fs::io::read_gdf(path); });
    EXPECT_EQ(e.where().file, path) << b.text;
    EXPECT_EQ(e.where().line, b.line) << b.text << "\n" << e.what();
    EXPECT_EQ(e.where().key_path, b.key) << b.text << "\n" << e.what();
  }
  EXPECT_THROW(fs::io::read_gdf((dir.path / "missing.gdf").string()), fs::core::FileError);
}

}  // namespace
