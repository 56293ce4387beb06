#pragma once
// `floatsweep post fatigue|extremes OUT.h5` (docs/usage.md, "Post-processing").

#include <string>

#include "scheduler/cli/post_case.hpp"

namespace floatsweep::scheduler::cli {

struct PostArgs {
  std::string analysis;  ///< "fatigue" or "extremes"
  std::string results_path;
  bool json = false;
  PostOptions options;
};

/// Reads every finished case of a results file (one run, or a campaign index and its
/// OUT.h5.d case files), computes, writes post/<analysis> back into each case's file and,
/// for a campaign, into /campaign of the index, and prints a table or JSON.
int post_command(const PostArgs& args);

}  // namespace floatsweep::scheduler::cli
