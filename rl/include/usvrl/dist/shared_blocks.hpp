#pragma once
/// @file shared_blocks.hpp
/// Memory that all ranks of one machine read directly (an MPI-3 shared window), for the
/// gradient exchange of ranks on one node (docs/distributed.md): each rank writes its partial
/// into its own block, publish() makes the blocks visible to all, and each rank adds the blocks
/// in the fixed tree itself. That replaces a collective's copies in and out of the transport by
/// the one write, so two ranks on two cores pay about what two threads do. The order of the sum
/// is the caller's, so the bits are those of any other exchange.

#include "usvrl/dist/communicator.hpp"

#include <cstddef>
#include <memory>

namespace usv::rl::dist {

class SharedBlocks {
 public:
  virtual ~SharedBlocks() = default;
  /// This rank's block of copy `copy` (copies alternate, so one publish per exchange suffices:
  /// a rank rewrites a copy only after every rank has passed the next publish, i.e. finished
  /// reading it).
  virtual char* mine(int copy) = 0;
  /// Rank `rank`'s block of copy `copy`, after publish().
  virtual const char* of(int rank, int copy) const = 0;
  /// Every rank's writes visible to every rank (a memory sync, a barrier, a memory sync).
  virtual void publish() = 0;
};

/// `bytes` per rank in `copies` alternating copies, when every rank of `comm` runs on this
/// machine and the program has MPI; else null (the caller exchanges by collectives). The
/// environment variable USV_MPI_NO_SHARED_MEMORY=1 asks for the collectives anyway; it must be
/// the same on every rank.
std::unique_ptr<SharedBlocks> make_shared_blocks(const Communicator& comm, std::size_t bytes,
                                                 int copies);

}  // namespace usv::rl::dist
