// Cases spread over processes and threads. With MPI the root (rank 0) hands out chunks on
// request, one at a time, and computes chunks itself on a second thread while its main thread
// answers requests: MPI is only ever called from the main thread (MPI_THREAD_FUNNELED).
#include "sentinel/cluster.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "sentinel/error.hpp"

#ifdef SENTINEL_HAVE_MPI
#include <mpi.h>
#endif

namespace sentinel {
namespace {

Cluster* current_cluster = nullptr;

/// The world size an MPI launcher announced to this process (0: not started by one). Open
/// MPI's mpirun sets OMPI_COMM_WORLD_SIZE, MPICH's Hydra and SLURM's srun PMI_SIZE, PMIx
/// launchers PMIX_RANK (without a size: then 1 at least).
std::size_t launcher_world_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::max<long>(1, std::atol(value));
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

/// Runs chunk `j`'s cases on `threads` threads; each result lands in its own slot.
std::vector<std::string> compute_chunk(std::size_t begin, std::size_t end, std::size_t threads,
                                       const std::function<std::string(std::size_t)>& compute) {
  std::vector<std::string> results(end - begin);
  tbb::task_arena arena(threads > 0 ? static_cast<int>(threads) : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(begin, end, [&](std::size_t i) { results[i - begin] = compute(i); });
  });
  return results;
}

#ifdef SENTINEL_HAVE_MPI
// Message tags: a worker asks for work (empty), returns a chunk's results (which also asks for
// more), and the root assigns a chunk (its number, or kNoMoreWork).
constexpr int kRequest = 1, kResult = 2, kAssign = 3;
constexpr std::uint64_t kNoMoreWork = ~std::uint64_t{0};

void put_u64(std::string& out, std::uint64_t v) {
  char bytes[8];
  std::memcpy(bytes, &v, 8);
  out.append(bytes, 8);
}
std::uint64_t get_u64(const std::string& in, std::size_t& at) {
  assert(at + 8 <= in.size());
  std::uint64_t v;
  std::memcpy(&v, in.data() + at, 8);
  at += 8;
  return v;
}

/// A chunk's results as one message: chunk number, count, then each result's length and bytes.
std::string encode_chunk(std::uint64_t chunk, const std::vector<std::string>& results) {
  std::string out;
  put_u64(out, chunk);
  put_u64(out, results.size());
  for (const std::string& r : results) {
    put_u64(out, r.size());
    out += r;
  }
  return out;
}
std::vector<std::string> decode_chunk(const std::string& in, std::uint64_t& chunk) {
  std::size_t at = 0;
  chunk = get_u64(in, at);
  std::vector<std::string> results(get_u64(in, at));
  for (std::string& r : results) {
    const std::size_t n = get_u64(in, at);
    assert(at + n <= in.size());
    r.assign(in, at, n);
    at += n;
  }
  return results;
}
#endif

}  // namespace

bool Cluster::mpi_built_in() {
#ifdef SENTINEL_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Cluster& Cluster::current() {
  if (!current_cluster) {
    // A library user who never made one: this process alone (no launcher is asked).
    static int argc = 0;
    static char** argv = nullptr;
    static Cluster plain(argc, argv);
    current_cluster = &plain;
  }
  return *current_cluster;
}

Cluster::Cluster(int& argc, char**& argv) {
  const std::size_t announced = argv ? launcher_world_size() : 0;
#ifdef SENTINEL_HAVE_MPI
  if (announced > 0) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    mpi_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_FUNNELED) {
      if (root()) std::cerr << "sentinel: error: this MPI cannot host threads (FUNNELED)\n";
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
#else
  (void)argc;
  if (announced > 1)
    throw InputError::plain("mpirun",
                            "this sentinel was built without MPI (install Open MPI, "
                            "libopenmpi-dev, and build again), so each of the " +
                                std::to_string(announced) +
                                " processes would run the whole command");
#endif
  current_cluster = this;
}

Cluster::~Cluster() {
  if (current_cluster == this) current_cluster = nullptr;
#ifdef SENTINEL_HAVE_MPI
  if (mpi_) MPI_Finalize();
#endif
}

std::uint64_t Cluster::agree(int status, std::uint64_t root_value) {
  assert(!agreed_);
  agreed_ = true;
  int worst = status;
#ifdef SENTINEL_HAVE_MPI
  if (mpi_) {
    std::vector<int> statuses(static_cast<std::size_t>(size_));
    MPI_Allgather(&status, 1, MPI_INT, statuses.data(), 1, MPI_INT, MPI_COMM_WORLD);
    MPI_Bcast(&root_value, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    root_failed_ = statuses[0] != 0;
    worst = *std::max_element(statuses.begin(), statuses.end());
  }
#endif
  if (worst != 0 && status == 0) throw ClusterStopped{worst};
  return root_value;
}

void Cluster::abort(int status) {
#ifdef SENTINEL_HAVE_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

Cluster::Share Cluster::run_cases(
    std::size_t first, std::size_t count, std::size_t chunk, std::size_t threads,
    const std::function<std::string(std::size_t)>& compute,
    const std::function<void(std::size_t, std::vector<std::string>&)>& deliver,
    const StopCondition& stop) {
  assert(agreed_ && chunk > 0);
  Share share;
  share.cases_by_rank.assign(static_cast<std::size_t>(size_), 0);
  const std::size_t chunks = first < count ? (count - first + chunk - 1) / chunk : 0;
  const auto begin_of = [&](std::size_t j) { return first + j * chunk; };
  const auto end_of = [&](std::size_t j) { return std::min(count, first + (j + 1) * chunk); };

  if (size_ == 1) {
    for (std::size_t j = 0; j < chunks; ++j) {
      if (stop.reached({})) break;
      std::vector<std::string> results = compute_chunk(begin_of(j), end_of(j), threads, compute);
      share.cases_by_rank[0] += results.size();
      deliver(begin_of(j), results);
    }
    return share;
  }

#ifdef SENTINEL_HAVE_MPI
  running_ = true;  // from here a failure anywhere must end every process (abort)
  if (!root()) {
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
    for (;;) {
      std::uint64_t j = 0;
      MPI_Recv(&j, 1, MPI_UINT64_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (j == kNoMoreWork) break;
      const std::vector<std::string> results =
          compute_chunk(begin_of(j), end_of(j), threads, compute);
      share.cases_by_rank[static_cast<std::size_t>(rank_)] += results.size();
      const std::string message = encode_chunk(j, results);
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kResult,
               MPI_COMM_WORLD);
    }
    running_ = false;
    return share;
  }

  // The root: a thread computing chunks, and this one answering the others and delivering.
  std::mutex mutex;
  std::size_t next = 0;             // the next chunk not yet handed out
  std::size_t chunks_out = chunks;  // the chunks handed out, all of them unless stopped
  std::map<std::size_t, std::vector<std::string>> finished;
  std::exception_ptr local_failure;
  // Once `stop` holds no chunk is handed out any more; those out are finished and delivered.
  const auto take = [&]() -> std::uint64_t {
    std::lock_guard<std::mutex> lock(mutex);
    if (next < chunks && stop.reached({})) chunks_out = next, next = chunks;
    return next < chunks ? next++ : kNoMoreWork;
  };
  std::thread local([&] {
    try {
      for (std::uint64_t j; (j = take()) != kNoMoreWork;) {
        std::vector<std::string> results = compute_chunk(begin_of(j), end_of(j), threads, compute);
        std::lock_guard<std::mutex> lock(mutex);
        share.cases_by_rank[0] += results.size();
        finished[j] = std::move(results);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      local_failure = std::current_exception();
      next = chunks;
    }
  });
  try {
    std::size_t delivered = 0;
    int working = size_ - 1;  // other processes not yet told that the work is done
    const auto owed = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      return chunks_out;
    };
    while (delivered < owed() || working > 0) {
      bool progressed = false;
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) {
        progressed = true;
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        std::string message(static_cast<std::size_t>(bytes), '\0');
        MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        if (status.MPI_TAG == kResult) {
          std::uint64_t j = 0;
          std::vector<std::string> results = decode_chunk(message, j);
          std::lock_guard<std::mutex> lock(mutex);
          share.cases_by_rank[static_cast<std::size_t>(status.MPI_SOURCE)] += results.size();
          finished[j] = std::move(results);
        }
        const std::uint64_t j = take();
        MPI_Send(&j, 1, MPI_UINT64_T, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
        if (j == kNoMoreWork) --working;
      }
      for (;;) {
        std::vector<std::string> results;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (local_failure) std::rethrow_exception(local_failure);
          const auto it = finished.find(delivered);
          if (it == finished.end()) break;
          results = std::move(it->second);
          finished.erase(it);
        }
        deliver(begin_of(delivered), results);
        ++delivered;
        progressed = true;
      }
      // Nothing to do: wait a little rather than spin, leaving the core to the computing.
      if (!progressed) std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      next = chunks;
    }
    local.join();
    throw;
  }
  local.join();
  running_ = false;
#endif
  return share;
}

}  // namespace sentinel
