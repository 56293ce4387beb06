#include "scheduler/execute/master.hpp"

#include <time.h>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

namespace floatsweep::scheduler {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Master::Master(CampaignStore& store, std::vector<CaseTask> tasks, RemoteWorkers* remote,
               TaskOptions options, CampaignProgress& progress)
    : store_(store),
      remote_(remote),
      options_(options),
      progress_(progress),
      cost_(store.cases_total(), 0.0),
      to_run_(tasks.size()) {
  options_.cancel = &cancel_;
  for (auto& t : tasks) {
    cost_.at(t.index) = t.cost;
    cost_left_ += t.cost;
    queue_.push_back(std::move(t));
  }
}

Master::~Master() = default;

std::optional<CaseTask> Master::next_task() {
  std::lock_guard lock(mutex_);
  if (queue_.empty()) return std::nullopt;
  CaseTask t = std::move(queue_.front());
  queue_.pop_front();
  return t;
}

void Master::compute_loop() {
  const double cpu0 = thread_cpu_seconds();
  // Written once, when the thread ends: run() reads them only after joining it.
  struct Tally {
    MasterReport& report;
    double cpu0;
    std::size_t cases = 0;
    ~Tally() {
      report.local_compute_cpu_s = thread_cpu_seconds() - cpu0;
      report.local_cases = cases;
    }
  } tally{report_, cpu0};
  while (!cancel_) {
    std::optional<CaseTask> task;
    {
      std::lock_guard lock(mutex_);
      if (queue_.empty()) return;
      task = std::move(queue_.front());
      queue_.pop_front();
      local_running_ = true;
    }
    Finished f{task->index, {}};
    try {
      f.results = run_task(*task, options_);
    } catch (const TaskCancelled&) {
      return;
    }
    task.reset();  // the case's YAML is no longer needed
    ++tally.cases;
    {
      std::lock_guard lock(mutex_);
      done_.push_back(std::move(f));
      local_running_ = false;
    }
    wake_.notify_one();
  }
}

void Master::finish(std::size_t index, core::CaseResults results) {
  report_.compute_s += results.wall_time_s;
  store_.commit(index, std::move(results));
  cost_done_ += cost_[index];
  cost_left_ -= cost_[index];
  ++finished_here_;
}

void Master::handle_remote() {
  while (true) {
    const auto t0 = Clock::now();
    auto message = remote_->poll();
    if (!message) return;
    auto& [worker, results] = *message;
    const std::size_t index = assigned_.at(static_cast<std::size_t>(worker));
    if (index == kNone) throw std::logic_error("a result from an idle worker");
    // The worker's next case first, so that it computes while this one is written.
    if (auto task = next_task()) {
      assigned_[worker] = task->index;
      remote_->send_task(worker, *task);
    } else {
      assigned_[worker] = kNone;
      remote_->send_stop(worker);
      --remote_busy_;
    }
    report_.busy_s += seconds_since(t0);
    finish(index, std::move(results));
  }
}

CampaignCounts Master::counts() const {
  CampaignCounts c;
  c.total = store_.cases_total();
  c.finished = store_.finished();
  c.failed = store_.failed();
  c.running = static_cast<std::size_t>(remote_busy_) + (local_running_ ? 1 : 0);
  c.cost_done = cost_done_;
  c.cost_left = cost_left_;
  return c;
}

MasterReport Master::run() {
  const auto start = Clock::now();
  const double cpu0 = thread_cpu_seconds();
  if (remote_) {
    assigned_.assign(static_cast<std::size_t>(remote_->count()), kNone);
    for (int w = 0; w < remote_->count(); ++w) {
      if (auto task = next_task()) {
        assigned_[w] = task->index;
        remote_->send_task(w, *task);
        ++remote_busy_;
      } else {
        remote_->send_stop(w);
      }
    }
  }
  std::thread compute([this] { compute_loop(); });
  try {
    while (finished_here_ < to_run_) {
      if (remote_) handle_remote();
      while (true) {
        std::optional<Finished> f;
        {
          std::lock_guard lock(mutex_);
          if (done_.empty()) break;
          f = std::move(done_.front());
          done_.pop_front();
        }
        finish(f->index, std::move(f->results));
      }
      store_.rebuild_if_due();
      progress_.update(counts());
      if (finished_here_ == to_run_) break;
      // Remote results arrive through MPI, which cannot wake a condition variable: poll
      // every 2 ms (a worker waits 1 ms on average per case, a fraction of a per cent of
      // even a short case; the polls cost about 1 % of one core).
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, remote_ ? std::chrono::milliseconds(2) : std::chrono::milliseconds(200),
                     [this] { return !done_.empty(); });
    }
    compute.join();
    store_.rebuild();
  } catch (...) {
    cancel_ = true;
    {
      std::lock_guard lock(mutex_);
      queue_.clear();
    }
    if (compute.joinable()) compute.join();
    throw;
  }
  progress_.finish(counts());
  report_.cases_run = finished_here_;
  report_.wall_s = seconds_since(start);
  report_.busy_s += store_.case_write_s() + store_.index_write_s();
  report_.master_cpu_s = thread_cpu_seconds() - cpu0;
  return report_;
}

}  // namespace floatsweep::scheduler
