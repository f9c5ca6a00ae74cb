// The processes one command runs on: this process alone, or every rank of an MPI job
// (`mpirun -np N sentinel batch|map`), and the numbered cases of a map or a sweep spread over
// them and over each one's threads (docs/maps.md, "On a cluster").
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sentinel/stop_condition.hpp"

namespace sentinel {

/// Thrown on every process of a job when another one failed before the work began (its own
/// message is printed by that process); `status` is the exit status the job ends with.
struct ClusterStopped {
  int status = 1;
};

/// The processes of one run. In a build with MPI, and only when an MPI launcher (mpirun,
/// mpiexec, srun) started this process, it is the ranks of MPI_COMM_WORLD and MPI is
/// initialised here; otherwise it is this process alone and costs nothing.
///
/// Protocol: every process parses and checks the same command; each then calls `agree`
/// exactly once, with its verdict (the CLI does so for a failure in its error handler, and
/// `start` does so on success). Only when all agree do they `run_cases` together, so that a
/// failure on any one process (a bad spec, an unwritable output on the root) ends the whole
/// job with one message and a status instead of leaving the others waiting.
class Cluster {
 public:
  Cluster(int& argc, char**& argv);
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  /// The process that reads inputs, writes every output and prints: rank 0.
  bool root() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Whether this build can run under MPI.
  static bool mpi_built_in();
  /// The process's cluster, once main() has made it (a plain one before).
  static Cluster& current();

  /// Every process's verdict: `status` 0 to go on, else the exit status this process would
  /// end with. Collective: every process calls it once per command. Returns `root_value` as
  /// the root gave it when all are 0; otherwise throws ClusterStopped with the worst status
  /// on every process that itself succeeded.
  std::uint64_t agree(int status, std::uint64_t root_value = 0);
  /// `agree(0, root_value)`.
  std::uint64_t start(std::uint64_t root_value = 0) { return agree(0, root_value); }
  /// Whether this process still owes its `agree` call (a failure before the work began).
  bool agreement_pending() const { return !agreed_; }
  /// Whether this process must print a failure of its own: the root always; another rank
  /// only when the root did not fail too (a failure every rank meets is printed once).
  bool should_report_failure() const { return root() || !root_failed_; }
  /// Whether several processes are running cases together now: a failure must end the job.
  bool running() const { return running_; }

  /// What `run_cases` reports per process: cases computed.
  struct Share {
    std::vector<std::size_t> cases_by_rank;
  };

  /// Computes `compute(i)` for every case i in [first, count), in chunks of `chunk`
  /// consecutive cases, each chunk on `threads` threads (0: every core) of one process: on
  /// the root alone, or handed out by the root one chunk at a time to whichever process asks
  /// next (the root computes as well), so that slow cases do not idle the others. On the
  /// root, `deliver(begin, results)` receives each chunk's results in case order (chunk after
  /// chunk, whatever order they finished in); other processes deliver nothing. Once `stop`
  /// holds (on the root: a cancel flag, a deadline) no further chunk is started; the chunks
  /// under way are finished and delivered, and `compute` may return "" for a case it stopped
  /// short of (the caller's deliver then keeps only what precedes it). Collective: every
  /// process calls it with the same arguments after `start`. A failure while the cases run
  /// ends the whole job (MPI_Abort).
  Share run_cases(std::size_t first, std::size_t count, std::size_t chunk, std::size_t threads,
                  const std::function<std::string(std::size_t)>& compute,
                  const std::function<void(std::size_t, std::vector<std::string>&)>& deliver,
                  const StopCondition& stop = {});

  /// Ends the job at once from any process (after a failure while the cases run).
  [[noreturn]] void abort(int status);

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false, agreed_ = false, root_failed_ = false, running_ = false;
};

}  // namespace sentinel
