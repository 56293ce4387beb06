#pragma once
// WAMIT's geometric data file (.gdf, WAMIT User Manual v7 section 6.1, low-order panels):
//   line 1: a header (free text)
//   line 2: ULEN GRAV          (m, m/s^2)
//   line 3: ISX ISY            (1: the mesh is one half or quarter of a symmetric body)
//   line 4: NPAN               (number of panels)
//   then 4 vertices per panel, x y z each (m), counter-clockwise seen from the fluid,
//   written 12 numbers per panel over any number of lines.
// Symmetric files are expanded to the whole body on reading (mirror images reversed in order
// so that their normals still point into the fluid).

#include <string>

#include "engine/panel/mesh.hpp"

namespace floatsweep::io {

struct GdfFile {
  std::string header;
  double ulen_m = 1.0, gravity_m_s2 = 9.80665;
  engine::panel::Mesh mesh;  ///< the whole body (expanded from ISX, ISY)
};

/// Throws core::FileError when the file cannot be read and core::InputError (file, line,
/// what was expected, what was found) for a malformed one.
GdfFile read_gdf(const std::string& path);

/// Writes the whole mesh (ISX = ISY = 0) to `path`, replacing it atomically. Throws
/// core::FileError when it cannot be written.
void write_gdf(const std::string& path, const engine::panel::Mesh& mesh, const std::string& header,
               double ulen_m = 1.0, double gravity_m_s2 = 9.80665);

}  // namespace floatsweep::io
