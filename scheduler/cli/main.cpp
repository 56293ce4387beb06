// floatsweep: the command line. Parses arguments and dispatches; every error becomes a
// message and an exit code in cli/exit_codes.cpp.

#include <CLI/CLI.hpp>
#include <iostream>

#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace cli = floatsweep::scheduler::cli;

int main(int argc, char** argv) {
  CLI::App app{
      "FloatSweep: coupled time-domain analysis of floating bodies, moorings and "
      "hawsers, and campaigns of such runs"};
  app.set_version_flag("--version", std::string("floatsweep ") + cli::version());
  app.require_subcommand(1);

  cli::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Run one analysis (static, decay or dynamic)");
  run_cmd->add_option("case", run.case_path, "Case file (YAML)")->required();
  run_cmd->add_option("-o,--output", run.output_path, "Results file (HDF5)")->required();
  run_cmd->add_flag("--quiet", run.quiet, "No progress on stderr");
  run_cmd->add_flag("--profile", run.profile, "Print timings and peak memory as JSON");

  std::string static_case;
  bool static_json = false;
  auto* static_cmd = app.add_subcommand("static", "Static equilibrium of a case");
  static_cmd->add_option("case", static_case, "Case file (YAML)")->required();
  static_cmd->add_flag("--json", static_json, "JSON on stdout");

  std::string summary_file;
  bool summary_json = false;
  auto* summary_cmd = app.add_subcommand("summary", "Statistics of every channel of every case");
  summary_cmd->add_option("results", summary_file, "Results file (HDF5)")->required();
  summary_cmd->add_flag("--json", summary_json, "JSON on stdout");

  std::string validate_file;
  auto* validate_cmd = app.add_subcommand("validate", "Check a case file; run nothing");
  validate_cmd->add_option("file", validate_file, "Case file (YAML)")->required();

  std::string campaign_file, campaign_out;
  auto* campaign_cmd = app.add_subcommand("campaign", "Run every case of a campaign");
  campaign_cmd->add_option("campaign", campaign_file, "Campaign file (YAML)")->required();
  campaign_cmd->add_option("-o,--output", campaign_out, "Results file (HDF5)");
  campaign_cmd->allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : cli::kBadInput;
  }

  if (*run_cmd) return cli::guarded([&] { return cli::run_command(run); });
  if (*static_cmd)
    return cli::guarded([&] { return cli::static_command(static_case, static_json); });
  if (*summary_cmd) {
    return cli::guarded([&] { return cli::summary_command(summary_file, summary_json); });
  }
  if (*validate_cmd) return cli::guarded([&] { return cli::validate_command(validate_file); });
  if (*campaign_cmd) {
    std::cerr << "floatsweep: error: campaigns are not in this version yet (the scheduler "
                 "issue); run a case with `floatsweep run`\n";
    return cli::kBadInput;
  }
  return cli::kBadInput;
}
