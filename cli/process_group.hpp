// The processes of one `mpirun -np K build/lgsim sweep|tune ...` launch (issue 9 item 3). Built with
// -DLGSIM_WITH_MPI=ON and started by mpirun, lgsim initialises MPI here; otherwise (built without MPI, or started
// on its own) it is one process and every call below is a no-op. Only cli/ knows MPI: the swarm
// (controller/tuning/) sees an evaluation hook, the sweep (scenarios/run/) a list of sample indices.
#pragma once

#include <string>
#include <vector>

namespace lgsim::cli {

class ProcessGroup {
 public:
  /// The group of this process; MPI is initialised on the first call when lgsim was started by mpirun
  /// (MPI_Finalize runs at exit).
  static ProcessGroup& get();
  /// The group if get() has been called, else null (for error handling: one process, nothing to abort).
  static const ProcessGroup* ifStarted();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
  ~ProcessGroup();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// The threads each process should run for a `--threads` value: the value itself, or for 0 the cores divided
  /// among the processes on this machine (OMPI_COMM_WORLD_LOCAL_SIZE or SLURM_NTASKS_PER_NODE), at least 1.
  [[nodiscard]] int threadsPerProcess(int requested) const;
  /// Rank 0: the one that draws the random numbers, gathers the results and writes the outputs.
  [[nodiscard]] bool isRoot() const { return rank_ == 0; }

  /// On rank 0: every rank's text, in rank order. On the others: empty. Collective.
  [[nodiscard]] std::vector<std::string> gather(const std::string& mine) const;
  /// Rank 0's text, on every rank. Collective.
  void broadcast(std::string& text) const;
  /// With more than one process: ends all of them with this exit code (an error on one rank would leave the
  /// others waiting in a collective). With one, returns.
  void abortAll(int exit_code) const;

 private:
  ProcessGroup();
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

}  // namespace lgsim::cli
