#pragma once
// The recorded time series of one case of a results file, column by column, for
// post-processing (`floatsweep post`): what summarise_channels saw when the case ran.

#include <string>
#include <vector>

namespace floatsweep::io {

/// One scalar channel: a column of a recorded dataset, named as the statistics name it
/// (`lines/l1/tension_a`, `lines/l1/tension_node_5`, `bodies/fpso/surge`).
struct RecordedChannel {
  std::string name;
  std::string units;
  std::vector<double> values;  ///< one per time sample
};

struct CaseRecords {
  std::string id;
  std::string status;           ///< "done" | "failed"
  std::string parameters_json;  ///< the case's campaign parameters (JSON object)
  std::string input;            ///< the case YAML as it was run
  std::vector<double> time_s;
  std::vector<RecordedChannel> channels;  ///< in the order the datasets were written
};

/// Which channels read_case_records returns.
enum class ChannelSelection {
  tensions,  ///< line ends, line nodes and connections: lines/*/tension_{a,b,node_N},
             ///< connections/*/tension
  all        ///< every recorded time series but a line's shape and derived utilisation
};

/// Reads case `id` of results file PATH (a case file, or the campaign index through its
/// external link). Throws core::FileError naming PATH when it is not a results file or the
/// case is missing.
CaseRecords read_case_records(const std::string& path, const std::string& id,
                              ChannelSelection selection);

/// The ids of the cases of a results file, in the order written.
std::vector<std::string> case_ids(const std::string& path);

/// Whether `name` is a tension channel (ChannelSelection::tensions).
bool is_tension_channel(const std::string& name);

}  // namespace floatsweep::io
