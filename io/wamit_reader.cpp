#include "io/wamit_reader.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/wamit_internal.hpp"

namespace floatsweep::io {

namespace hydro = engine::hydro;

hydro::HydroDatabase read_wamit(const std::string& root, double ulen_m, double rho_kg_m3,
                                double g_m_s2) {
  if (!(ulen_m > 0.0) || !(rho_kg_m3 > 0.0) || !(g_m_s2 > 0.0))
    throw std::invalid_argument("read_wamit: ULEN, rho and g must be > 0");
  hydro::HydroDatabase db;
  db.root = root;
  db.ulen_m = ulen_m;
  db.rho_kg_m3 = rho_kg_m3;
  db.g_m_s2 = g_m_s2;

  // The .1 file fixes the number of bodies every other file is checked against.
  const auto radiation = wamit::read_table(root + ".1");
  if (!radiation) throw core::FileError(root + ".1", "missing " + root + ".1");
  wamit::read_radiation(*radiation, db);

  if (const auto t = wamit::read_table(root + ".3")) {
    wamit::read_excitation(*t, hydro::ExcitationSource::diffraction, db);
  } else if (const auto t2 = wamit::read_table(root + ".2")) {
    wamit::read_excitation(*t2, hydro::ExcitationSource::haskind, db);
  }
  if (const auto t = wamit::read_table(root + ".hst")) wamit::read_hydrostatics(*t, db);

  // Pressure integration (.9) gives all six modes; momentum (.8) only surge, sway and yaw.
  if (const auto t = wamit::read_table(root + ".9")) {
    wamit::read_mean_drift(*t, hydro::MeanDriftSource::pressure, db);
    std::error_code ec;
    if (std::filesystem::exists(root + ".8", ec))
      db.notes.push_back(root + ".8 not used: the mean drift comes from " + root + ".9");
  } else if (const auto t8 = wamit::read_table(root + ".8")) {
    wamit::read_mean_drift(*t8, hydro::MeanDriftSource::momentum, db);
  }
  if (const auto t = wamit::read_table(root + ".12d"))
    wamit::read_qtf(*t, hydro::QtfKind::difference, db);
  if (const auto t = wamit::read_table(root + ".12s")) {
    wamit::read_qtf(*t, hydro::QtfKind::sum, db);
    db.notes.push_back(root +
                       ".12s (sum-frequency QTF) read but not used: this version has no "
                       "sum-frequency loads (springing, ringing)");
  }
  // Files of the set that no reader uses yet: said so, not passed over in silence.
  for (const char* ext : {".ss", ".ssexctn"}) {
    std::error_code ec;
    if (std::filesystem::exists(root + ext, ec))
      db.notes.push_back(root + ext +
                         " (state-space fit) not used: the radiation memory is the convolution "
                         "of the retardation function from ROOT.1 (docs/theory.md section 9)");
  }
  return db;
}

}  // namespace floatsweep::io
