#pragma once
/// @file communicator.hpp
/// The processes of a run (docs/distributed.md): MPI_COMM_WORLD when the program was built with
/// MPI and started by mpirun or srun, else one process. It offers only collectives whose result
/// does not depend on the order in which messages arrive (gathers, broadcasts, a barrier), never
/// MPI_Allreduce, whose summation order is the library's: a distributed sum gathers the partial
/// sums and adds them in a fixed order (tree_sum.hpp), so it is bitwise the same for any rank
/// count.

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace usv::rl::dist {

class Communicator {
 public:
  /// The run's processes. The first call initialises MPI when a launcher started this process
  /// (its environment names a rank); a program started by hand is one process, MPI untouched.
  static Communicator& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  /// Every rank's `bytes` bytes (the same count on every rank) into `received`, rank after rank
  /// (size() * bytes).
  void allgather_bytes(const void* send, std::size_t bytes, void* received) const;
  /// Block q of `send` (blocks of `bytes` bytes, one per rank) to rank q; block r of `received`
  /// from rank r.
  void alltoall_bytes(const void* send, std::size_t bytes, void* received) const;
  /// Every rank's `send`, in rank order; the sizes may differ between ranks.
  std::vector<std::string> allgather_variable(const std::string& send) const;
  /// Rank 0's `bytes` on every rank.
  void broadcast(std::string& bytes) const;
  void barrier() const;
  /// Ends every rank after an error on one (MPI_Abort): the others would wait forever in their
  /// next collective. One process: exits with `code`.
  [[noreturn]] void abort(int code) const;
  /// MPI_Finalize, once, at the end of main (nothing without MPI).
  void finalize();

  /// `count` values of every rank into `received` (size() * count), rank after rank.
  template <class T>
  void allgather(const T* send, std::size_t count, T* received) const {
    static_assert(std::is_trivially_copyable_v<T>);
    allgather_bytes(send, count * sizeof(T), received);
  }
  template <class T>
  std::vector<T> allgather(const T& value) const {
    std::vector<T> all(static_cast<std::size_t>(size_));
    allgather(&value, 1, all.data());
    return all;
  }

 private:
  Communicator();
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

/// Whether this binary was built with MPI (USV_MPI).
bool built_with_mpi();

/// The environment variables by which a launcher (mpirun, srun) tells a process it is a rank.
const std::vector<const char*>& launcher_variables();

}  // namespace usv::rl::dist
