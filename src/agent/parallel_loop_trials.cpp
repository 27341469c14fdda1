#include "nidplan/agent/parallel_loop_trials.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <optional>
#include <utility>

#include "nidplan/util/bytes.h"
#include "nidplan/util/error.h"

namespace nidplan::agent {

namespace {

enum ResultKind : std::uint8_t { kTrial = 0, kInputError = 1 };

// The trials' results as they end, handed on in trial order: a trial that ends before one
// before it waits here. The first failure in trial order, or what on_trial throws, ends the
// run: the trials after it are not started, and those under way are dropped when they end.
class InTrialOrder {
 public:
  InTrialOrder(std::size_t first, std::size_t end,
               const std::function<void(const CheckpointedTrial&, int)>& on_trial)
      : on_trial_(on_trial), slots_(end - first), first_(first), next_(first), failed_at_(end) {}

  // Whether trial k is still to run.
  bool wanted(std::size_t k) {
    std::lock_guard<std::mutex> lock(mutex_);
    return !stopped_ && k < failed_at_;
  }
  void ended(std::size_t k, CheckpointedTrial trial) {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[k - first_].trial = std::move(trial);
    handOn();
  }
  void failed(std::size_t k, std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[k - first_].error = std::move(error);
    failed_at_ = std::min(failed_at_, k);
    handOn();
  }
  // Once every trial has ended and none failed.
  std::vector<CheckpointedTrial> take() {
    std::vector<CheckpointedTrial> out;
    for (Slot& s : slots_)
      out.push_back(std::move(*s.trial));
    return out;
  }

 private:
  struct Slot {
    std::optional<CheckpointedTrial> trial;
    std::exception_ptr error;
  };

  // Under the lock: on_trial for each trial whose turn has come; what ends the run is thrown
  // once, from the thread whose trial made it the turn of the failure.
  void handOn() {
    while (!stopped_ && next_ - first_ < slots_.size()) {
      Slot& s = slots_[next_ - first_];
      if (s.error) {
        stopped_ = true;
        std::rethrow_exception(s.error);
      }
      if (!s.trial)
        return;
      try {
        if (on_trial_)
          on_trial_(*s.trial, static_cast<int>(next_));
      } catch (...) {
        stopped_ = true;
        throw;
      }
      ++next_;
    }
  }

  const std::function<void(const CheckpointedTrial&, int)>& on_trial_;
  std::mutex mutex_;
  std::vector<Slot> slots_;
  std::size_t first_, next_, failed_at_;
  bool stopped_ = false;
};

}  // namespace

LoopTrialServer::LoopTrialServer(PlannerFactory planners, const relational::Domain& domain,
                                 const ActionPrimitives& primitives, const motion::Scene& world,
                                 const LoopSettings& settings, double noise, TrialExtra extra)
    : planners_(std::move(planners)),
      domain_(domain),
      primitives_(primitives),
      world_(world),
      settings_(settings),
      noise_(noise),
      extra_(std::move(extra)) {
  checkLoopTrials(1, noise, 0);
}

std::string LoopTrialServer::request(int k) {
  util::ByteWriter w;
  w.put(static_cast<std::uint64_t>(k));
  return w.bytes();
}

std::string LoopTrialServer::serve(const std::string& request) const {
  util::ByteReader in(request);
  const auto k = static_cast<int>(in.get<std::uint64_t>());
  util::ByteWriter out;
  try {
    const std::string trial = checkpointedTrialText(runHere(k, {}), domain_);
    out.put(std::uint8_t{kTrial}).put(trial);
  } catch (const util::InputError& e) {
    const util::SourceLocation& at = e.where();
    // without a place, what() is the message alone
    const bool placed = std::string(e.what()) != e.message();
    out.put(std::uint8_t{kInputError}).put(std::uint8_t{placed}).put(at.file);
    out.put(static_cast<std::int32_t>(at.line)).put(static_cast<std::int32_t>(at.column));
    out.put(e.message());
  }
  return out.bytes();
}

CheckpointedTrial LoopTrialServer::read(const std::string& result) const {
  util::ByteReader in(result);
  if (in.get<std::uint8_t>() == kTrial)
    return readCheckpointedTrial(in.text(), domain_, "a loop trial's result");
  const bool placed = in.get<std::uint8_t>() != 0;
  util::SourceLocation at;
  at.file = in.text();
  at.line = in.get<std::int32_t>();
  at.column = in.get<std::int32_t>();
  const std::string message = in.text();
  if (!placed)
    throw util::InputError(message);
  throw util::InputError(at, message);
}

CheckpointedTrial LoopTrialServer::runHere(
    int k, const std::function<void(const LoopStep&)>& on_step) const {
  std::unique_ptr<planning::Planner> planner;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (idle_.empty()) {
      planner = planners_();
    } else {
      planner = std::move(idle_.back());
      idle_.pop_back();
    }
  }
  // the planner is reseeded at the start of every trial: it goes back for the next one even
  // after a trial that threw
  struct GiveBack {
    const LoopTrialServer& server;
    std::unique_ptr<planning::Planner>& planner;
    ~GiveBack() {
      std::lock_guard<std::mutex> lock(server.mutex_);
      server.idle_.push_back(std::move(planner));
    }
  } give_back{*this, planner};
  CheckpointedTrial c;
  c.trial = runLoopTrial(*planner, primitives_, world_, settings_, noise_, k, on_step);
  if (extra_)
    c.extra = extra_(c.trial);
  return c;
}

std::vector<LoopTrial> runLoopTrials(util::TrialExecutor& executor, const LoopTrialServer& server,
                                     int trials, const LoopTrialsReport& report,
                                     std::vector<CheckpointedTrial> resumed) {
  checkLoopTrials(trials, server.noise(), resumed.size());
  std::vector<LoopTrial> out;
  for (std::size_t k = 0; k < resumed.size(); ++k) {
    if (report.on_trial)
      report.on_trial(resumed[k], static_cast<int>(k));
    out.push_back(std::move(resumed[k].trial));
  }
  const std::size_t first = out.size(), end = static_cast<std::size_t>(trials);
  InTrialOrder order(first, end, report.on_trial);
  executor.parallelFor(end - first, [&](std::size_t i) {
    const std::size_t k = first + i;
    if (!order.wanted(k))
      return;
    CheckpointedTrial c;
    try {
      c = k == 0 && report.whole_first
              ? server.runHere(0, report.on_step)
              : server.read(executor.run(LoopTrialServer::request(static_cast<int>(k))));
    } catch (...) {
      order.failed(k, std::current_exception());
      return;
    }
    order.ended(k, std::move(c));
  });
  for (CheckpointedTrial& c : order.take())
    out.push_back(std::move(c.trial));
  return out;
}

}  // namespace nidplan::agent
