#pragma once
// Test helper: a Model from YAML text, through the product's own reader.

#include <string>

#include "engine/model/model.hpp"
#include "io/case_reader.hpp"

namespace floatsweep::testing {

inline model::Case case_from_yaml(const std::string& yaml) {
  return io::parse_case(yaml, "<test>", ".");
}

}  // namespace floatsweep::testing
