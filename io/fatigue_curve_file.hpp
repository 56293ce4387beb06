#pragma once
// User fatigue curves from a file (`floatsweep post fatigue --curves FILE`), YAML or CSV
// by the file's extension (docs/usage.md, "Fatigue curve files"):
//
//   curves:                                  # YAML
//     - {name: my-chain, type: tn, m: 3.0, k: 500, source: "supplier tests, 2024"}
//     - {name: my-wire, type: tn, m: 4.09, log10_k: 3.2, log10_k_per_mean_ratio: -2.79}
//     - {name: my-sn, type: sn, m: 3.0, k: 6.0e10}
//
//   name,type,m,k,log10_k_per_mean_ratio,source   # CSV: this header, then one curve a line
//   my-chain,tn,3.0,500,0,supplier tests
//
// Every error is a core::InputError naming the file, line, key, what was expected and
// what was found.

#include <string>
#include <vector>

#include "engine/post/fatigue_curves.hpp"

namespace floatsweep::io {

std::vector<engine::post::FatigueCurve> read_curve_file(const std::string& path);

/// The same from text; `label` names it in errors, its extension chooses the format.
std::vector<engine::post::FatigueCurve> parse_curve_file(const std::string& text,
                                                         const std::string& label);

}  // namespace floatsweep::io
