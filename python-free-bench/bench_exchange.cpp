// The learner's exchange between MPI ranks (docs/distributed.md): one minibatch's gradient of the
// paper's actor and critic (360,709 floats, 1.44 MB) reduce-scattered and gathered back as
// ShardSum does it (MPI_Alltoall of slices, MPI_Allgather of the summed slices, and the loss
// sums), timed over many minibatches. Run under mpirun: mpirun -np 2 build/bench_exchange.
#include "usvrl/dist/communicator.hpp"

#include "usv/memory.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <new>
#include <vector>

int main(int argc, char** argv) try {
  CLI::App app{"Time of the learner's per-minibatch exchange (docs/distributed.md)"};
  long long floats = 180482 + 180225 + 2;  // actor, critic, log_std of the paper's networks
  int repeats = 320;                       // the modern profile's minibatches per update
  app.add_option("--floats", floats, "gradient entries")->capture_default_str();
  app.add_option("--repeats", repeats, "exchanges timed")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  usv::rl::dist::Communicator& comm = usv::rl::dist::Communicator::world();
  const int ranks = comm.size();
  const long long slice = (floats + ranks - 1) / ranks;
  std::vector<float> padded(slice * ranks, 1.0f), received(slice * ranks), summed(slice),
      gathered(slice * ranks);
  std::array<double, 6> sums{};
  std::vector<std::array<double, 6>> all_sums(ranks);
  const auto exchange = [&] {
    comm.alltoall_bytes(padded.data(), slice * sizeof(float), received.data());
    std::fill(summed.begin(), summed.end(), 0.0f);
    for (int r = 0; r < ranks; ++r) {
      for (long long i = 0; i < slice; ++i) summed[i] += received[r * slice + i];
    }
    comm.allgather(summed.data(), static_cast<std::size_t>(slice), gathered.data());
    comm.allgather(&sums, 1, all_sums.data());
  };
  exchange();  // warm-up
  comm.barrier();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) exchange();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (comm.root()) {
    std::printf("%d ranks, %lld floats (%.2f MB): %d exchanges in %.3f s, %.3f ms each\n", ranks,
                floats, floats * 4e-6, repeats, s, 1e3 * s / repeats);
  }
  comm.finalize();
  return 0;
} catch (const std::bad_alloc&) {
  usv::report_out_of_memory("bench_exchange");
  return 1;
}
