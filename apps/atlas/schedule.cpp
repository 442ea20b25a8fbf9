#include "atlas/schedule.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "atlas/slice.hpp"
#include "command.hpp"

namespace catena::app::atlas {

namespace {

// What a worker did with a slice, as it travels to rank 0.
enum class Did : int { done, failed, timeout, skipped };

// A slice whose files cannot be written (a full disk, say) is failed without an outcome (the index
// says so) and the others go on.
Did work(const Run& run, int i) {
  const SliceJob& s = run.spec->slices[std::size_t(i)];
  try {
    if (const auto o = recorded(run.dir, s, *run.spec, run.retry_failed); o) return Did::skipped;
    switch (run_slice(run.exe, run.dir, s, *run.spec).status) {
      case SliceStatus::done: return Did::done;
      case SliceStatus::timeout: return Did::timeout;
      case SliceStatus::failed: break;
    }
  } catch (const std::exception& e) {
    progress("atlas", "slice " + std::to_string(i) + ": " + e.what());
  }
  return Did::failed;
}

// The tally and the progress line, shared by the workers of one process.
class Counter {
 public:
  explicit Counter(int total) : total_(total) {}
  void add(int i, Did d, const std::vector<SliceJob>& slices) {
    std::lock_guard<std::mutex> lock(m_);
    (d == Did::done ? t_.done : d == Did::failed ? t_.failed : d == Did::timeout ? t_.timeout : t_.skipped)++;
    const SliceJob& s = slices[std::size_t(i)];
    static const char* words[] = {"done", "failed", "timeout", "skipped"};
    progress("atlas", std::to_string(t_.done + t_.failed + t_.timeout + t_.skipped) + "/" + std::to_string(total_) +
                          ": slice " + std::to_string(i) + " (" + s.stack + ", z " + shown(s.z) + ") " + words[int(d)]);
  }
  Tally tally() {
    std::lock_guard<std::mutex> lock(m_);
    return t_;
  }

 private:
  std::mutex m_;
  Tally t_;
  int total_;
};

constexpr int kAsk = 1, kGive = 2;

// A wait that does not spin: Open MPI's blocking calls poll the network at full speed, which
// would take a core from the slices.
void wait(MPI_Request& r) {
  for (int done = 0;;) {
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

Tally run_threads(const Run& run, int threads) {
  const int n = int(run.spec->slices.size());
  Counter counter(n);
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&] {
      for (int i; (i = next++) < n;) counter.add(i, work(run, i), run.spec->slices);
    });
  for (std::thread& t : pool) t.join();
  return counter.tally();
}

void wait_for(int& value, int root) {
  MPI_Request r;
  MPI_Ibcast(&value, 1, MPI_INT, root, MPI_COMM_WORLD, &r);
  wait(r);
}

Tally run_mpi(const Run& run, int rank, int size) {
  const int n = int(run.spec->slices.size());
  if (rank != 0) {
    // Ask with the previous slice's result ({-1, 0} at first), until rank 0 answers -1.
    Tally mine;
    int said[2] = {-1, 0};
    for (;;) {
      MPI_Send(said, 2, MPI_INT, 0, kAsk, MPI_COMM_WORLD);
      int i = -1;
      MPI_Request r;
      MPI_Irecv(&i, 1, MPI_INT, 0, kGive, MPI_COMM_WORLD, &r);
      wait(r);
      if (i < 0) return mine;
      const Did d = work(run, i);
      said[0] = i;
      said[1] = int(d);
    }
  }
  Counter counter(n);
  std::atomic<int> next{0};
  std::thread local([&] {
    for (int i; (i = next++) < n;) counter.add(i, work(run, i), run.spec->slices);
  });
  for (int asking = size - 1; asking > 0;) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int said[2];
    MPI_Recv(said, 2, MPI_INT, st.MPI_SOURCE, kAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (said[0] >= 0) counter.add(said[0], Did(said[1]), run.spec->slices);
    int i = next++;
    if (i >= n) {
      i = -1;
      --asking;
    }
    MPI_Send(&i, 1, MPI_INT, st.MPI_SOURCE, kGive, MPI_COMM_WORLD);
  }
  local.join();
  return counter.tally();
}

}  // namespace catena::app::atlas
