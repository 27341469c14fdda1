#include "mpi_executor.h"

#include <mpi.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <iterator>
#include <list>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "nidplan/util/bytes.h"
#include "nidplan/util/thread_pool.h"

namespace nidplan::util::detail {

namespace {

enum Tag : int { kHello = 1, kTrial = 2, kResult = 3, kStop = 4 };

// MPI's own waits spin on a core; a trial takes milliseconds to seconds, so the messengers
// poll MPI, and only while a message can come, and leave the cores to the trials otherwise;
// their own threads wake them at once with what they have to send. Rank 0 polls at kPoll while
// messages come, and less often the longer none has come, up to kPollMax: at a fixed 200 us, a
// run of 100 ms trials woke it 5,000 times a second on the core its own trial runs on, and cost
// 6 to 8% more CPU than the same run on two threads of one process.
constexpr std::chrono::microseconds kPoll(200);
constexpr std::chrono::microseconds kPollMax(3200);

// The wait before the next poll: an eighth of the time since the last message, within
// [kPoll, kPollMax].
class PollInterval {
 public:
  std::chrono::microseconds next(bool busy) {
    const auto now = std::chrono::steady_clock::now();
    if (busy)
      last_ = now;
    const auto quiet = std::chrono::duration_cast<std::chrono::microseconds>(now - last_);
    return std::clamp(quiet / 8, kPoll, kPollMax);
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Each worker is sent one trial more than it has threads, so that a thread there that finishes
// finds its next trial waiting: otherwise it waits for rank 0's messenger to see the result and
// send the next one, which took 5.6 ms a trial (median; 7% of a worker's time) on 2 cores, where
// rank 0's messenger wakes on the core its own trial thread holds.
constexpr std::size_t kReserve = 1;

// The cores this rank may run on: mpirun binds each rank to one core (with 2 ranks or fewer)
// or to one socket by default, whatever the machine has.
std::size_t usableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0)
    return std::max<std::size_t>(1, std::thread::hardware_concurrency());
  return static_cast<std::size_t>(std::max(1, CPU_COUNT(&set)));
}

// 0: one thread per usable core. More threads than this rank's cores share them, which mpirun's
// default binding does to `--threads` without a word: said on stderr, once per rank.
std::size_t threadsOf(std::size_t threads) {
  const std::size_t cores = usableCores();
  if (threads > cores && cores < std::thread::hardware_concurrency() && mpiCluster().size > 1) {
    static const bool said = [&] {
      std::fprintf(stderr,
                   "nidplan: rank %d runs %zu trial threads on the %zu core%s mpirun bound it "
                   "to: start it with mpirun --bind-to none (docs/cluster.md)\n",
                   mpiCluster().rank, threads, cores, cores == 1 ? "" : "s");
      return true;
    }();
    (void)said;
  }
  return threads ? threads : cores;
}

// Messages on their way: sent without blocking, so that two ranks sending each other a message
// too long to go eagerly never wait on each other; each stays here until MPI is done with it.
class Outbox {
 public:
  void send(std::string bytes, int to, int tag) {
    pending_.emplace_back(MPI_REQUEST_NULL, std::move(bytes));
    auto& [request, text] = pending_.back();
    MPI_Isend(text.data(), static_cast<int>(text.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD,
              &request);
  }
  void progress() {
    for (auto m = pending_.begin(); m != pending_.end();) {
      int done = 0;
      MPI_Test(&m->first, &done, MPI_STATUS_IGNORE);
      m = done ? pending_.erase(m) : std::next(m);
    }
  }
  bool empty() const { return pending_.empty(); }
  void flush() {
    for (auto& m : pending_)
      MPI_Wait(&m.first, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  std::list<std::pair<MPI_Request, std::string>> pending_;
};

// The message MPI_Iprobe found.
std::string receive(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

class Mpi {
 public:
  Mpi() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED)
      throw std::runtime_error("MPI gives no MPI_THREAD_SERIALIZED");
    MPI_Comm_rank(MPI_COMM_WORLD, &cluster_.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &cluster_.size);
  }
  ~Mpi() { MPI_Finalize(); }
  const MpiCluster& cluster() const { return cluster_; }

 private:
  MpiCluster cluster_;
};

// A trial waiting for a worker, or on one.
struct Pending {
  std::string trial, result;
  bool done = false, failed = false;
};

// Rank 0: `local` threads here, and a messenger thread that hands queued trials to the workers
// with room for one (their credits: the threads each announced and kReserve, less the trials it
// holds).
class MpiExecutor : public TrialExecutor {
 public:
  MpiExecutor(std::size_t threads, TrialFunction trial)
      : trial_(std::move(trial)), local_free_(threadsOf(threads)) {
    std::size_t remote = 0;
    for (int r = 1; r < mpiCluster().size; ++r) {
      std::uint64_t count = 0;
      MPI_Recv(&count, 1, MPI_UINT64_T, r, kHello, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      credits_[r] = static_cast<std::size_t>(count) + kReserve;
      remote += credits_[r];
    }
    pool_ = std::make_unique<ThreadPool>(local_free_ + remote);
    messenger_ = std::thread([this] { communicate(); });
  }
  ~MpiExecutor() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    messenger_.join();
  }

  std::size_t size() const override { return pool_->size(); }
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) override {
    pool_->parallelFor(n, f);
  }

  // Here when a thread of this process is free (the pool has as many threads as there is room
  // for trials here and on the workers, so otherwise a worker has room).
  std::string run(const std::string& trial) override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (local_free_ > 0) {
      --local_free_;
      lock.unlock();
      struct Release {
        MpiExecutor& e;
        ~Release() {
          std::lock_guard<std::mutex> back(e.mutex_);
          ++e.local_free_;
        }
      } release{*this};
      return trial_(trial);
    }
    Pending p{trial, {}, false, false};
    queue_.push_back(&p);
    wake_.notify_one();
    done_.wait(lock, [&] { return p.done; });
    if (p.failed)
      throw std::runtime_error(p.result);
    return p.result;
  }

 private:
  void communicate() {
    for (;;) {
      outbox_.progress();
      bool busy = receiveResult();
      std::unique_lock<std::mutex> lock(mutex_);
      while (!queue_.empty()) {
        auto to =
            std::max_element(credits_.begin(), credits_.end(),
                             [](const auto& a, const auto& b) { return a.second < b.second; });
        if (to == credits_.end() || to->second == 0)
          break;
        Pending* p = queue_.front();
        queue_.pop_front();
        --to->second;
        const std::uint64_t id = next_id_++;
        sent_[id] = p;
        lock.unlock();
        ByteWriter w;
        w.put(id).put(p->trial);
        outbox_.send(w.bytes(), to->first, kTrial);
        lock.lock();
        busy = true;
      }
      if (stop_ && queue_.empty() && sent_.empty())
        break;
      // with no trial on a worker no result can come, and MPI need not be polled until this
      // process has a trial to send; otherwise at the poll's interval
      const auto wait = poll_.next(busy);
      if (!busy && sent_.empty() && outbox_.empty())
        wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      else if (!busy)
        wake_.wait_for(lock, wait, [&] { return stop_ || !queue_.empty(); });
    }
    for (int r = 1; r < mpiCluster().size; ++r)
      outbox_.send(std::string(), r, kStop);
    outbox_.flush();
  }

  bool receiveResult() {
    int found = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &found, &status);
    if (!found)
      return false;
    const std::string bytes = receive(status);
    ByteReader r(bytes);
    const auto id = r.get<std::uint64_t>();
    const bool ok = r.get<std::uint8_t>() != 0;
    std::string result = r.text();
    std::lock_guard<std::mutex> lock(mutex_);
    Pending* p = sent_.at(id);
    sent_.erase(id);
    ++credits_[status.MPI_SOURCE];
    p->result = ok ? std::move(result)
                   : "rank " + std::to_string(status.MPI_SOURCE) + ": " + std::move(result);
    p->failed = !ok;
    p->done = true;
    done_.notify_all();
    return true;
  }

  TrialFunction trial_;
  std::unique_ptr<ThreadPool> pool_;
  std::thread messenger_;
  std::mutex mutex_;
  std::condition_variable done_, wake_;  // a trial done; the messenger's work
  std::size_t local_free_;
  std::map<int, std::size_t> credits_;  // by worker rank
  std::deque<Pending*> queue_;
  std::map<std::uint64_t, Pending*> sent_;
  std::uint64_t next_id_ = 0;
  Outbox outbox_;      // the messenger's alone
  PollInterval poll_;  // the messenger's alone
  bool stop_ = false;
};

}  // namespace

const MpiCluster& mpiCluster() {
  static const Mpi mpi;
  return mpi.cluster();
}

std::unique_ptr<TrialExecutor> makeMpiExecutor(std::size_t threads, TrialFunction trial) {
  return std::make_unique<MpiExecutor>(threads, std::move(trial));
}

void serveTrials(std::size_t threads, const TrialFunction& trial) {
  const std::uint64_t count = threadsOf(threads);
  const std::uint64_t room = count + kReserve;  // the most trials rank 0 sends here at once
  MPI_Send(&count, 1, MPI_UINT64_T, 0, kHello, MPI_COMM_WORLD);
  std::mutex mutex;
  std::condition_variable wake, sent;       // a trial for the threads; a result for the messenger
  std::deque<std::string> inbox, finished;  // trials as sent; results to send
  std::uint64_t held = 0;                   // trials received whose result is not yet sent
  bool stop = false;
  Outbox mail;
  std::vector<std::thread> threads_here;
  for (std::uint64_t t = 0; t < count; ++t)
    threads_here.emplace_back([&] {
      std::unique_lock<std::mutex> lock(mutex);
      for (;;) {
        wake.wait(lock, [&] { return stop || !inbox.empty(); });
        if (inbox.empty())
          return;
        const std::string message = std::move(inbox.front());
        inbox.pop_front();
        lock.unlock();
        ByteReader r(message);
        const auto id = r.get<std::uint64_t>();
        ByteWriter w;
        w.put(id);
        try {
          const std::string result = trial(r.text());
          w.put(std::uint8_t{1}).put(result);
        } catch (const std::exception& e) {
          w.put(std::uint8_t{0}).put(std::string(e.what()));
        }
        lock.lock();
        finished.push_back(w.bytes());
        sent.notify_one();
      }
    });
  for (bool stopped = false; !stopped;) {
    bool busy = false;
    int found = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &status);
    if (found) {
      std::string message = receive(status);
      stopped = status.MPI_TAG == kStop;
      if (!stopped) {
        std::lock_guard<std::mutex> lock(mutex);
        ++held;
        inbox.push_back(std::move(message));
        wake.notify_one();
      }
      busy = true;
    }
    std::deque<std::string> results;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // rank 0 sends no more trials than there is room for, and stop only when it holds no
      // trial here: with the room full nothing can come, and MPI need not be polled (its
      // wakes would take the trials' cores) until a result is to be sent; otherwise the poll
      // stays at kPoll (a thread here may be waiting for a trial, its core free)
      if (!busy && finished.empty() && held == room && mail.empty())
        sent.wait(lock, [&] { return !finished.empty(); });
      else if (!busy && finished.empty())
        sent.wait_for(lock, kPoll, [&] { return !finished.empty(); });
      held -= finished.size();
      results.swap(finished);
    }
    for (const std::string& r : results)
      mail.send(r, 0, kResult);
    mail.progress();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  wake.notify_all();
  for (std::thread& t : threads_here)
    t.join();
  mail.flush();
}

}  // namespace nidplan::util::detail
