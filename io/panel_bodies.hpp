#pragma once
// The bodies of `floatsweep hydro solve` (docs/usage.md): a GDF mesh (one body), or a YAML
// file listing bodies by shape or GDF file, each with a panel size, a position [x, y, yaw]
// and the height of its reference point:
//   bodies:
//     - name: spar
//       cylinder: [18.595, 198.12]   # or box: [L, B, T], hemisphere: R,
//       size: 6.0                    #    ship: [L_pp, B, T, C_b, C_m], gdf: hull.gdf
//       position: [0, 0, 0]          # m, m, deg
//       reference_z: 0               # m
// Each mesh is in its body's frame (z up, z = 0 the waterline); positioning happens later.

#include <string>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/panel/mesh.hpp"

namespace floatsweep::io {

struct PanelBody {
  std::string name;            ///< the YAML name, else "body N"
  std::string source;          ///< what the mesh is: "vertical cylinder R T ... m", a GDF path
  engine::panel::Mesh mesh;    ///< in the body's own frame, one body
  core::Vec3 position;         ///< x (m), y (m), yaw (deg): where it sits in the set
  double reference_z_m = 0.0;  ///< the reference point is (x, y, reference_z)
  bool positioned = false;     ///< the file gave `position`
};

/// The bodies of a .gdf (one, at the origin) or a .yaml/.yml file. Relative GDF paths in a
/// YAML file are taken from the YAML file's folder. Throws core::FileError for a file that
/// cannot be read and core::InputError, located, for a bad one.
std::vector<PanelBody> read_panel_bodies(const std::string& path);

}  // namespace floatsweep::io
