#include <iostream>
#include <string>

#include "engine/build/build_system.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"
#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/expand.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {
namespace {

const char* design_name(CampaignDesign d) {
  switch (d) {
    case CampaignDesign::grid:
      return "grid";
    case CampaignDesign::zip:
      return "zip";
    case CampaignDesign::lhs:
      return "lhs";
  }
  return "?";
}

}  // namespace

int validate_command(const std::string& path) {
  if (is_campaign_file(path)) {
    const CampaignSpec spec = read_campaign(path);
    const auto cases = expand(spec);
    std::cout << path << ": ok (campaign " << spec.name << ", design " << design_name(spec.design)
              << ", " << spec.parameters.size() << " parameters, " << cases.size()
              << " cases, base " << spec.base_file << ")\n";
    return kOk;
  }
  const model::Case c = io::read_case(path);
  // Also refuse what this version cannot run, so that `validate` never passes a case `run`
  // would reject.
  const auto sys = engine::build::build_system(c, io::load_hydro(c));
  std::cout << path << ": ok (" << c.bodies.size() << " bodies, " << c.connections.size()
            << " connections, " << c.lines.size() << " lines, " << sys.size() << " unknowns)\n";
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
