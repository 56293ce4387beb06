// The campaign's results on disk: per-case files, the index OUT.h5 with its tables and
// external links, resume's reading back, and the output folder's checks and lock.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "engine/core/errors.hpp"
#include "execute_test_util.hpp"
#include "io/h5_util.hpp"
#include "io/results_reader.hpp"
#include "scheduler/execute/campaign_store.hpp"
#include "scheduler/execute/campaign_summary.hpp"
#include "scheduler/execute/output_folder.hpp"
#include "scheduler/execute/resume.hpp"

namespace floatsweep::scheduler {
namespace {

using testing::ScratchDir;
using testing::synthetic_results;

CampaignLayout layout_of_three() {
  CampaignLayout l;
  l.program_version = "test";
  l.campaign_name = "three";
  l.campaign_file = "three.yaml";
  l.ids = {"c-000000000001", "c-000000000002", "c-000000000003"};
  IndexTable::Parameter k{"k", "connections[hawser].stiffness", true, {1, 2, 3}, {}};
  IndexTable::Parameter mode{"status", "analysis.mode", false, {}, {"a", "b", "c"}};
  l.parameters = {k, mode};
  return l;
}

TEST(ExecuteStore, IndexHoldsTablesAndLinksOnlyFinishedCases) {
  ScratchDir dir("index");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  const OutputLock lock = prepare_output(paths, false);
  CampaignStore store(paths, layout_of_three());
  store.commit(2, synthetic_results("ignored", 3.0));
  store.commit(0, synthetic_results("ignored", 1.0, /*done=*/false));
  store.rebuild();
  EXPECT_EQ(store.finished(), 2u);
  EXPECT_EQ(store.failed(), 1u);
  EXPECT_TRUE(is_campaign_index(paths.index));

  io::h5::File f{H5Fopen(paths.index.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
  ASSERT_TRUE(f.valid());
  io::h5::Group g{H5Gopen2(f.get(), "campaign", H5P_DEFAULT)};
  // Design order, not the order they finished in.
  EXPECT_EQ(io::h5::read_strings(paths.index, g.get(), "id", "/campaign/id"),
            (std::vector<std::string>{"c-000000000001", "c-000000000003"}));
  EXPECT_EQ(io::h5::read_strings(paths.index, g.get(), "status", "/campaign/status"),
            (std::vector<std::string>{"failed", "done"}));
  EXPECT_EQ(io::h5::read_doubles(paths.index, g.get(), "k", "/campaign/k"),
            (std::vector<double>{1, 3}));
  // A parameter named like a column of the table is renamed, not clobbering it.
  EXPECT_EQ(
      io::h5::read_strings(paths.index, g.get(), "parameter.status", "/campaign/parameter.status"),
      (std::vector<std::string>{"a", "c"}));
  io::h5::Group stats{H5Gopen2(g.get(), "statistics", H5P_DEFAULT)};
  std::vector<hsize_t> dims;
  const auto max =
      io::h5::read_doubles(paths.index, stats.get(), "max", "/campaign/statistics/max", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{2, 1}));
  EXPECT_TRUE(std::isnan(max[0]));  // failed: no statistics in the tables
  EXPECT_EQ(max[1], 12.0);
  const auto mpm = io::h5::read_doubles(paths.index, stats.get(), "rayleigh_mpm",
                                        "/campaign/statistics/rayleigh_mpm");
  EXPECT_GT(mpm[1], 3.0 * 2.4);  // mean + std sqrt(2 ln(5 s / 2 s))

  // /cases/<id> reaches into the per-case file through the external link.
  const auto summaries = io::read_summaries(paths.index);
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[1].id, "c-000000000003");
  EXPECT_EQ(summaries[1].status, "done");
  EXPECT_EQ(summaries[0].status, "failed");
  EXPECT_NE(summaries[0].error.find("it broke"), std::string::npos);
}

TEST(ExecuteStore, StoredCaseReadsBackTheSameRow) {
  ScratchDir dir("row");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  const OutputLock lock = prepare_output(paths, false);
  CampaignStore store(paths, layout_of_three());
  core::CaseResults r = synthetic_results("c-000000000002", 2.0);
  const CaseRow expected = row_from_results(r);
  store.commit(1, r);
  std::string why;
  const auto stored = read_stored_case(paths.case_file("c-000000000002"), "c-000000000002", why);
  ASSERT_TRUE(stored) << why;
  EXPECT_EQ(stored->input, r.input_yaml);
  EXPECT_EQ(stored->parameters_json, parameters_json(r.parameters));
  ASSERT_EQ(stored->row.channels.size(), expected.channels.size());
  for (std::size_t k = 0; k < expected.channels[0].values.size(); ++k)
    EXPECT_EQ(stored->row.channels[0].values[k], expected.channels[0].values[k]) << k;
  EXPECT_FALSE(read_stored_case(paths.case_file("c-000000000002"), "c-000000000009", why));
  EXPECT_FALSE(why.empty());
}

TEST(ExecuteStore, ResumeKeepsMatchingFilesAndRerunsTheRest) {
  ScratchDir dir("resume");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  std::vector<CaseTask> tasks(3);
  for (std::size_t i = 0; i < 3; ++i) {
    tasks[i].index = i;
    tasks[i].id = layout_of_three().ids[i];
    tasks[i].parameters = {{"k", std::to_string(i + 1)}};
    tasks[i].yaml = "floatsweep: 1\nname: " + tasks[i].id + "\n";
  }
  {
    const OutputLock lock = prepare_output(paths, false);
    CampaignStore store(paths, layout_of_three());
    store.commit(0, synthetic_results(tasks[0].id, 1.0));           // parameters k=1: matches
    core::CaseResults other = synthetic_results(tasks[1].id, 5.0);  // k=5: does not
    store.commit(1, other);
  }
  const OutputLock lock = prepare_output(paths, true);
  CampaignStore store(paths, layout_of_three());
  const ResumeScan scan = scan_finished_cases(tasks, store);
  EXPECT_EQ(scan.restored, 1u);
  EXPECT_EQ(scan.to_run, (std::vector<std::size_t>{1, 2}));
  ASSERT_EQ(scan.warnings.size(), 1u);
  EXPECT_NE(scan.warnings[0].find("other parameters"), std::string::npos);
  EXPECT_EQ(store.finished(), 1u);
}

TEST(ExecuteStore, OutputIsNeverOverwrittenAndIsLocked) {
  ScratchDir dir("lock");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  {
    const OutputLock lock = prepare_output(paths, false);
    // A second campaign into the same place, even resuming, is refused while it runs.
    EXPECT_THROW(prepare_output(paths, true), core::FileError);
    std::ofstream(paths.folder + "/c-000000000001.h5.tmp-12345") << "half written";
  }
  EXPECT_THROW(prepare_output(paths, false), core::FileError);  // exists: needs --resume
  const OutputLock lock = prepare_output(paths, true);
  EXPECT_FALSE(std::filesystem::exists(paths.folder + "/c-000000000001.h5.tmp-12345"));

  ScratchDir other("notindex");
  const std::string plain = other.file("run.h5");
  std::ofstream(plain) << "not a campaign index";
  EXPECT_THROW(prepare_output(OutputPaths::for_index(plain), true), core::FileError);
}

TEST(ExecuteStore, SummaryNamesUnknownChannelsAndStatistics) {
  ScratchDir dir("summary");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  const OutputLock lock = prepare_output(paths, false);
  CampaignStore store(paths, layout_of_three());
  store.commit(0, synthetic_results("x", 1.0));
  store.rebuild();
  const std::string text = format_campaign_summary(paths.index, {}, {"max"});
  EXPECT_NE(text.find("1 of 3 cases finished"), std::string::npos) << text;
  EXPECT_NE(text.find("channel connections/hawser/tension [N]"), std::string::npos) << text;
  EXPECT_THROW(format_campaign_summary(paths.index, {"nope"}, {}), core::InputError);
  EXPECT_THROW(format_campaign_summary(paths.index, {}, {"median"}), core::InputError);
}

}  // namespace
}  // namespace floatsweep::scheduler
