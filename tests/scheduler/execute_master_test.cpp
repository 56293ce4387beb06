// The master's dynamic queue: every case runs exactly once, whether by its own compute
// thread or by remote workers (here threads standing in for MPI ranks), failures are
// recorded and the campaign goes on; cost estimates order the queue.

#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <thread>

#include "execute_test_util.hpp"
#include "scheduler/execute/campaign_store.hpp"
#include "scheduler/execute/master.hpp"

namespace floatsweep::scheduler {
namespace {

using testing::quick_task;
using testing::ScratchDir;

/// Remote workers as threads: what MpiWorkers does over MPI, in process.
class ThreadWorkers : public RemoteWorkers {
 public:
  explicit ThreadWorkers(int n) : n_(n) {}
  ~ThreadWorkers() override {
    for (auto& t : threads_) t.join();
  }
  int count() const override { return n_; }
  void send_task(int worker, const CaseTask& task) override {
    {
      std::lock_guard lock(mutex_);
      ++ran_by_[worker];
    }
    threads_.emplace_back([this, worker, task] {
      core::CaseResults r = run_task(task, {});
      std::lock_guard lock(mutex_);
      ready_.emplace_back(worker, std::move(r));
    });
  }
  void send_stop(int) override { ++stops_; }
  std::optional<std::pair<int, core::CaseResults>> poll() override {
    std::lock_guard lock(mutex_);
    if (ready_.empty()) return std::nullopt;
    auto r = std::move(ready_.front());
    ready_.erase(ready_.begin());
    return r;
  }
  int stops_ = 0;
  std::map<int, int> ran_by_;

 private:
  int n_;
  std::mutex mutex_;
  std::vector<std::pair<int, core::CaseResults>> ready_;
  std::vector<std::thread> threads_;
};

CampaignLayout layout_for(const std::vector<CaseTask>& tasks) {
  CampaignLayout l;
  l.program_version = "test";
  l.campaign_name = "master-test";
  IndexTable::Parameter n{"n", "x", true, {}, {}};
  for (const auto& t : tasks) {
    l.ids.push_back(t.id);
    n.numbers.push_back(static_cast<double>(t.index));
  }
  l.parameters = {n};
  return l;
}

TEST(ExecuteMaster, EveryCaseRunsOnceAcrossLocalAndRemoteWorkers) {
  ScratchDir dir("master");
  std::vector<CaseTask> tasks;
  for (std::size_t i = 0; i < 7; ++i) tasks.push_back(quick_task(i, 20.0 + 10.0 * i));
  // One case without a static equilibrium (the reader accepts it): the shuttle pushed towards
  // the FPSO with its mooring removed, the tension-only hawser slack. Recorded as failed.
  auto edit = [](std::string& s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  edit(tasks[3].yaml, "{constant: [-5.0e4,", "{constant: [5.0e4,");
  edit(tasks[3].yaml, "    b: {anchor: [-1390, 0, 0]}\n    stiffness: 2.389e5",
       "    b: {anchor: [-1390, 0, 0]}\n    stiffness: 0");
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  const OutputLock lock = prepare_output(paths, false);
  CampaignStore store(paths, layout_for(tasks));
  store.set_min_interval(0.0);
  CampaignProgress progress("test", /*quiet=*/true);
  ThreadWorkers remote(2);
  Master master(store, tasks, &remote, {}, progress);
  const MasterReport report = master.run();

  EXPECT_EQ(report.cases_run, 7u);
  EXPECT_EQ(store.finished(), 7u);
  EXPECT_EQ(store.failed(), 1u);
  EXPECT_EQ(remote.stops_, 2);
  int remote_cases = 0;
  for (const auto& [w, n] : remote.ran_by_) remote_cases += n;
  EXPECT_EQ(remote_cases + static_cast<int>(report.local_cases), 7);
  for (const auto& t : tasks) EXPECT_TRUE(std::filesystem::exists(paths.case_file(t.id))) << t.id;
  EXPECT_GE(store.rebuilds(), 1u);
}

TEST(ExecuteMaster, SerialRunWithoutRemoteWorkers) {
  ScratchDir dir("serial");
  std::vector<CaseTask> tasks{quick_task(0, 10.0), quick_task(1, 10.0)};
  const OutputPaths paths = OutputPaths::for_index(dir.file("out.h5"));
  const OutputLock lock = prepare_output(paths, false);
  CampaignStore store(paths, layout_for(tasks));
  CampaignProgress progress("test", true);
  Master master(store, tasks, nullptr, {}, progress);
  const MasterReport report = master.run();
  EXPECT_EQ(report.local_cases, 2u);
  EXPECT_EQ(store.failed(), 0u);
  EXPECT_TRUE(std::filesystem::exists(paths.index));
}

TEST(ExecuteMaster, RunTaskRecordsRefusedInputAsAFailedCase) {
  CaseTask t = quick_task(0, 10.0);
  t.yaml = "floatsweep: 1\nname: broken\n";  // no bodies, no analysis
  const core::CaseResults r = run_task(t, {});
  EXPECT_EQ(r.status, core::CaseStatus::failed);
  EXPECT_FALSE(r.error.empty());
  EXPECT_EQ(r.id, t.id);
  EXPECT_EQ(r.parameters, t.parameters);
  EXPECT_EQ(r.input_yaml, t.yaml);
}

TEST(ExecuteMaster, CostGrowsWithStepsAndUnknowns) {
  const double short_case = estimate_cost(quick_task(0, 100.0));
  const double long_case = estimate_cost(quick_task(1, 400.0));
  EXPECT_GT(short_case, 0.0);
  EXPECT_NEAR(long_case / short_case, 4.0, 1e-9);
  CaseTask broken = quick_task(2, 10.0);
  broken.yaml = "not: a case";
  EXPECT_EQ(estimate_cost(broken), 0.0);
}

}  // namespace
}  // namespace floatsweep::scheduler
