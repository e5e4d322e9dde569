// The run's processes over MPI, or one process without it (usvrl/dist/communicator.hpp).
#include "usvrl/dist/communicator.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifdef USV_HAVE_MPI
#include <mpi.h>
#endif

namespace usv::rl::dist {
namespace {

bool started_by_launcher() {
  for (const char* name : launcher_variables()) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace

const std::vector<const char*>& launcher_variables() {
  // Open MPI's mpirun, and Slurm's srun through PMIx or PMI-2, name the rank in the environment
  static const std::vector<const char*> names = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK",
                                                 "PMI_SIZE"};
  return names;
}

bool built_with_mpi() {
#ifdef USV_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Communicator::Communicator() {
#ifdef USV_HAVE_MPI
  if (!started_by_launcher()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) {
    // only the main thread calls MPI; OpenMP threads never do
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  if (started_by_launcher()) {
    std::fprintf(stderr,
                 "usv: warning: started by an MPI launcher, but built without MPI: every "
                 "process runs alone (docs/distributed.md)\n");
  }
#endif
}

Communicator& Communicator::world() {
  static Communicator instance;
  return instance;
}

void Communicator::allgather_bytes(const void* send, std::size_t bytes, void* received) const {
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    MPI_Allgather(send, static_cast<int>(bytes), MPI_BYTE, received, static_cast<int>(bytes),
                  MPI_BYTE, MPI_COMM_WORLD);
    return;
  }
#endif
  if (bytes > 0) std::memcpy(received, send, bytes);
}

void Communicator::alltoall_bytes(const void* send, std::size_t bytes, void* received) const {
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    MPI_Alltoall(send, static_cast<int>(bytes), MPI_BYTE, received, static_cast<int>(bytes),
                 MPI_BYTE, MPI_COMM_WORLD);
    return;
  }
#endif
  if (bytes > 0) std::memcpy(received, send, bytes);
}

std::vector<std::string> Communicator::allgather_variable(const std::string& send) const {
  const std::vector<long long> sizes = allgather(static_cast<long long>(send.size()));
  std::vector<std::string> all(sizes.size());
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    std::vector<int> counts(sizes.begin(), sizes.end()), offsets(sizes.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    std::string joined(static_cast<std::size_t>(offsets.back() + counts.back()), '\0');
    MPI_Allgatherv(send.data(), static_cast<int>(send.size()), MPI_BYTE, joined.data(),
                   counts.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
    for (std::size_t r = 0; r < all.size(); ++r) all[r] = joined.substr(offsets[r], counts[r]);
    return all;
  }
#endif
  all[0] = send;
  return all;
}

void Communicator::broadcast(std::string& bytes) const {
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    long long n = static_cast<long long>(bytes.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    bytes.resize(static_cast<std::size_t>(n));
    MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD);
  }
#else
  (void)bytes;
#endif
}

void Communicator::barrier() const {
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void Communicator::abort(int code) const {
#ifdef USV_HAVE_MPI
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

void Communicator::finalize() {
#ifdef USV_HAVE_MPI
  if (mpi_) {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (finalised == 0) MPI_Finalize();
    mpi_ = false;
  }
#endif
}

}  // namespace usv::rl::dist
