#include "cli/process_group.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#ifdef LGSIM_WITH_MPI
#include <mpi.h>
#endif

namespace lgsim::cli {

namespace {
/// True when a launcher (Open MPI's mpirun, or a PMI/PMIx one such as srun) started this process.
bool startedByMpiLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}
}  // namespace

namespace {
const ProcessGroup* started_group = nullptr;
}

ProcessGroup& ProcessGroup::get() {
  static ProcessGroup group;
  started_group = &group;
  return group;
}

const ProcessGroup* ProcessGroup::ifStarted() { return started_group; }

ProcessGroup::ProcessGroup() {
#ifdef LGSIM_WITH_MPI
  if (!startedByMpiLauncher()) return;
  int provided = 0;
  // Only the main thread calls MPI; the thread pools inside a rank never do.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  (void)startedByMpiLauncher;
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef LGSIM_WITH_MPI
  if (initialised_) MPI_Finalize();
#endif
}

int ProcessGroup::threadsPerProcess(int requested) const {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int local = 1;
  if (size_ > 1) {
    for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "SLURM_NTASKS_PER_NODE"}) {
      if (const char* text = std::getenv(v)) {
        local = std::max(1, std::atoi(text));
        break;
      }
    }
  }
  return std::max(1, cores / local);
}

std::vector<std::string> ProcessGroup::gather(const std::string& mine) const {
  if (size_ == 1) return {mine};
#ifdef LGSIM_WITH_MPI
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(isRoot() ? size_ : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(lengths.size());
  int total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = total;
    total += lengths[r];
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (std::size_t r = 0; r < lengths.size(); ++r) out.push_back(all.substr(offsets[r], lengths[r]));
  return out;
#else
  return {mine};
#endif
}

void ProcessGroup::broadcast(std::string& text) const {
  if (size_ == 1) return;
#ifdef LGSIM_WITH_MPI
  unsigned long long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(length);
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
  (void)text;
#endif
}

void ProcessGroup::abortAll(int exit_code) const {
  if (size_ == 1) return;
#ifdef LGSIM_WITH_MPI
  MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

}  // namespace lgsim::cli
