// `floatsweep hydro inspect ROOT`: what a WAMIT data set holds, and with a case that uses it,
// the natural periods from M, A(w) and C (io/wamit_reader, engine/hydro/hydro_describe).

#include <filesystem>
#include <iostream>

#include "engine/bodies/rigid_body.hpp"
#include "engine/hydro/hydro_describe.hpp"
#include "io/case_reader.hpp"
#include "io/wamit_reader.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {
namespace {

std::string canonical(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

int hydro_inspect_command(const HydroInspectArgs& args) {
  double rho = args.rho_kg_m3, g = args.g_m_s2, ulen = args.ulen_m;
  std::optional<model::Case> c;
  if (!args.case_path.empty()) {
    c = io::read_case(args.case_path);
    rho = c->environment.water_density_kg_m3;
    g = c->environment.gravity_m_s2;
    for (const auto& set : c->hydro) {
      if (canonical(set.wamit_path) == canonical(args.root)) ulen = set.length_scale_m;
    }
  }
  const auto db = io::read_wamit(args.root, ulen, rho, g);
  std::optional<Eigen::MatrixXd> mass;
  if (c) {
    // The rigid-body mass (plus any constant added mass) of each case body on this set.
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(db.dof_count(), db.dof_count());
    bool any = false;
    for (const auto& set : c->hydro) {
      if (canonical(set.wamit_path) != canonical(args.root)) continue;
      for (const auto& b : c->bodies) {
        if (b.hydro.set != set.name || b.hydro.body > db.body_count) continue;
        const int o = 6 * (b.hydro.body - 1);
        m.block<6, 6>(o, o) =
            engine::bodies::rigid_body_mass_matrix(b.mass_kg, b.cog_m, b.inertia_cog_kg_m2) +
            b.added_mass;
        any = true;
      }
    }
    if (any) mass = m;
  }
  std::cout << engine::hydro::describe(db, mass);
  if (!mass) {
    std::cout << "(give --case CASE.yaml, a case whose bodies use this data set, for natural "
                 "periods)\n";
  }
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
