#pragma once
// Reader of a WAMIT numeric-output data set into an engine::hydro::HydroDatabase.
//
// Conventions: WAMIT User Manual v7, chapter 3 (definitions and normalisations: 3.1
// hydrostatics, 3.2 added mass and damping, 3.3 exciting forces, 3.8 mean drift, 3.9 zero and
// infinite periods), chapter 5 (numeric output files, 5.2 and 5.6) and chapter 11 (the
// second-order .12d/.12s files). docs/hydro-data.md lists what is read and the pitfalls.

#include <string>

#include "engine/hydro/hydro_database.hpp"

namespace floatsweep::io {

/// Reads ROOT.1 (required), ROOT.3 (else ROOT.2), ROOT.hst, ROOT.9 (else ROOT.8), ROOT.12d
/// and ROOT.12s where present, and re-dimensionalises them with the WAMIT length scale
/// `ulen_m` (m), water density `rho_kg_m3` (kg/m^3) and gravity `g_m_s2` (m/s^2), which must
/// be the values of the WAMIT run. The number of bodies N comes from the mode indices of
/// ROOT.1. Warnings (swapped PER codes, skipped rows) go to the returned database's notes.
///
/// Throws core::FileError (path ROOT.1, "missing ROOT.1") without ROOT.1, or for a file that
/// exists but cannot be read; core::InputError at the WAMIT file and line for a truncated
/// line, a field that is not a number, a mode index outside 1..6N or a duplicate entry;
/// std::invalid_argument for a non-positive ulen_m, rho_kg_m3 or g_m_s2.
engine::hydro::HydroDatabase read_wamit(const std::string& root, double ulen_m, double rho_kg_m3,
                                        double g_m_s2);

}  // namespace floatsweep::io
