// Blocks in an MPI-3 shared window (usvrl/dist/shared_blocks.hpp).
#include "usvrl/dist/shared_blocks.hpp"

#include <cstdlib>
#include <string>

#ifdef USV_HAVE_MPI
#include <mpi.h>
#endif

namespace usv::rl::dist {

#ifdef USV_HAVE_MPI
namespace {

class WindowBlocks final : public SharedBlocks {
 public:
  WindowBlocks(MPI_Comm node, std::size_t bytes, int copies, int rank, int ranks)
      : node_(node), stride_(bytes), copies_(copies), rank_(rank), ranks_(ranks) {
    // one contiguous window, rank 0 allocating all of it: copy c, rank r at (c * R + r) * bytes
    const MPI_Aint size = rank == 0 ? static_cast<MPI_Aint>(bytes * copies * ranks) : 0;
    MPI_Win_allocate_shared(size, 1, MPI_INFO_NULL, node_, &base_, &window_);
    MPI_Aint got = 0;
    int unit = 0;
    MPI_Win_shared_query(window_, 0, &got, &unit, &base_);
    MPI_Win_lock_all(MPI_MODE_NOCHECK, window_);
  }
  ~WindowBlocks() override {
    MPI_Win_unlock_all(window_);
    MPI_Win_free(&window_);
    MPI_Comm_free(&node_);
  }
  char* mine(int copy) override { return block(rank_, copy); }
  const char* of(int rank, int copy) const override { return block(rank, copy); }
  void publish() override {
    MPI_Win_sync(window_);
    MPI_Barrier(node_);
    MPI_Win_sync(window_);
  }

 private:
  char* block(int rank, int copy) const {
    return static_cast<char*>(base_) +
           (static_cast<std::size_t>(copy % copies_) * ranks_ + rank) * stride_;
  }
  MPI_Comm node_;
  MPI_Win window_ = MPI_WIN_NULL;
  void* base_ = nullptr;
  std::size_t stride_;
  int copies_, rank_, ranks_;
};

}  // namespace
#endif

std::unique_ptr<SharedBlocks> make_shared_blocks(const Communicator& comm, std::size_t bytes,
                                                 int copies) {
#ifdef USV_HAVE_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0 || comm.size() < 2) return nullptr;
  // the collectives' path on one machine too, to compare or to test it (docs/distributed.md)
  const char* off = std::getenv("USV_MPI_NO_SHARED_MEMORY");
  if (off != nullptr && std::string(off) == "1") return nullptr;
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_size = 0;
  MPI_Comm_size(node, &node_size);
  // every rank learns whether all are on one machine: the exchange must be the same everywhere
  const std::vector<int> sizes = comm.allgather(node_size);
  bool one_node = true;
  for (const int s : sizes) one_node = one_node && s == comm.size();
  if (!one_node) {
    MPI_Comm_free(&node);
    return nullptr;
  }
  return std::make_unique<WindowBlocks>(node, bytes, copies, comm.rank(), comm.size());
#else
  (void)comm;
  (void)bytes;
  (void)copies;
  return nullptr;
#endif
}

}  // namespace usv::rl::dist
