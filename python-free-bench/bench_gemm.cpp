// GEMM backends for the learner, side by side in one run
// (docs/benchmarks.md#gemm-backends-for-the-learner): Eigen float (the learner's backend),
// OpenBLAS and BLIS cblas_sgemm loaded with dlopen, OpenBLAS's cblas_sbgemm when exported, and an
// AVX-512 BF16 kernel fed from float, on every product of the actor's and critic's forward and
// backward passes.
#include "support/bf16_gemm.hpp"
#include "support/cblas_library.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/gemm_timing.hpp"

#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <new>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace {

using usv::bench::GemmShape;

struct Result {
  GemmShape shape;
  int threads = 0;
  std::string backend;
  double seconds = 0;  // per call, conversion included
  double convert_s = -1, kernel_s = -1, error = -1;
};

std::string shape_label(const GemmShape& s) {
  char text[64];
  std::snprintf(text, sizeof text, "%-6s L%d %-5s %4d x %4d x %4d", s.network.c_str(), s.layer,
                usv::bench::product_name(s.product), s.m, s.n, s.k);
  return text;
}

struct Bench {
  double seconds = 0.2;
  std::vector<const usv::bench::CblasLibrary*> libraries;
  bool bf16 = false;
  std::vector<Result> results;

  void add(const GemmShape& s, int threads, const std::string& backend, double per_call,
           double error, double convert_s = -1, double kernel_s = -1) {
    results.push_back({s, threads, backend, per_call, convert_s, kernel_s, error});
  }

  void run(const GemmShape& shape, int threads) {
    using namespace usv::bench;
    GemmOperands x(shape);
    eigen_gemm(x);  // reference: Eigen on a zeroed C
    const Eigen::MatrixXf reference = x.c;
    // 2 threads are for reference only: shorter cells, no bf16 kernel (it runs on one thread)
    const double cell = threads == 1 ? seconds : seconds / 4;
    Eigen::setNbThreads(threads);
    add(shape, threads, "Eigen", seconds_per_call([&] { eigen_gemm(x); }, cell), 0);
    Eigen::setNbThreads(1);
    for (const CblasLibrary* lib : libraries) {
      const auto sgemm = [lib](GemmOperands& o) { cblas_gemm(lib->sgemm(), o); };
      const double error = max_relative_error(x, reference, sgemm);
      lib->set_threads(threads);
      add(shape, threads, lib->name(), seconds_per_call([&] { sgemm(x); }, cell), error);
      lib->set_threads(1);
      // OpenBLAS's workers spin about 2^28 cycles after a threaded call: let them park
      if (threads > 1 && lib->name() == "OpenBLAS") {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (threads == 1 && lib->sbgemm() != nullptr && bf16) {
        const Bf16Timing t = time_sbgemm(lib->sbgemm(), x, reference, seconds);
        add(shape, 1, lib->name() + " sbgemm", t.convert_s + t.kernel_s, t.max_relative_error,
            t.convert_s, t.kernel_s);
      }
    }
    if (threads == 1 && bf16) {
      const Bf16Timing t = time_bf16_kernel(x, reference, seconds);
      add(shape, 1, "bf16 AVX-512", t.convert_s + t.kernel_s, t.max_relative_error, t.convert_s,
          t.kernel_s);
    }
  }
};

// Per (network, samples, threads, backend): one pass over all its products, flops over seconds;
// in the order the results came, so the backends keep their columns.
std::vector<Result> learner_sums(const std::vector<Result>& results) {
  std::vector<Result> sums;
  std::vector<double> flops;
  for (const Result& r : results) {
    std::size_t i = 0;
    while (i < sums.size() &&
           (sums[i].shape.network != r.shape.network || sums[i].shape.samples != r.shape.samples ||
            sums[i].threads != r.threads || sums[i].backend != r.backend)) {
      ++i;
    }
    if (i == sums.size()) {
      sums.push_back(r);
      sums[i].seconds = sums[i].convert_s = sums[i].kernel_s = 0;
      sums[i].shape.layer = -1;
      flops.push_back(0);
    }
    sums[i].seconds += r.seconds;
    if (r.convert_s >= 0) sums[i].convert_s += r.convert_s;
    if (r.kernel_s >= 0) sums[i].kernel_s += r.kernel_s;
    sums[i].error = std::max(sums[i].error, r.error);
    flops[i] += r.shape.flops();
  }
  for (std::size_t i = 0; i < sums.size(); ++i) {
    if (sums[i].kernel_s == 0) sums[i].convert_s = sums[i].kernel_s = -1;
    // an equivalent shape m = k = 1, n = flops / 2, so that flops() is the sum's
    sums[i].shape.m = sums[i].shape.k = 1;
    sums[i].shape.n = static_cast<int>(flops[i] / 2);
  }
  std::stable_sort(sums.begin(), sums.end(), [](const Result& a, const Result& b) {
    return std::tie(a.shape.samples, a.shape.network, a.threads) <
           std::tie(b.shape.samples, b.shape.network, b.threads);
  });
  return sums;
}

double eigen_seconds(const std::vector<Result>& results, const Result& r) {
  for (const Result& e : results) {
    if (e.backend == "Eigen" && e.threads == r.threads && e.shape.network == r.shape.network &&
        e.shape.samples == r.shape.samples && e.shape.layer == r.shape.layer &&
        e.shape.product == r.shape.product) {
      return e.seconds;
    }
  }
  return 0;
}

void print_row(const std::vector<Result>& rows, const std::vector<Result>& all, std::size_t first,
               std::size_t end, const std::string& label) {
  std::printf("%-34s %3d", label.c_str(), rows[first].threads);
  for (std::size_t i = first; i < end; ++i) {
    const Result& r = rows[i];
    const double gflops = r.shape.flops() / r.seconds / 1e9;
    if (r.backend == "Eigen") {
      std::printf(" %8.1f", gflops);
    } else {
      std::printf(" %8.1f %5.2fx", gflops, eigen_seconds(all, r) / r.seconds);
    }
    if (r.kernel_s >= 0) {
      std::printf(" %7.1f %4.0f%% %7.1e", r.shape.flops() / r.kernel_s / 1e9,
                  100 * r.convert_s / r.seconds, r.error);
    }
  }
  std::printf("\n");
  std::fflush(stdout);
}

void write_csv(std::ofstream& csv, const std::vector<Result>& rows,
               const std::vector<Result>& all) {
  for (const Result& r : rows) {
    const bool sum = r.shape.layer < 0;
    csv << r.shape.network << "," << (sum ? "all" : std::to_string(r.shape.layer)) << ","
        << (sum ? "all" : usv::bench::product_name(r.shape.product)) << ",";
    if (sum) {
      csv << ",,,";
    } else {
      csv << r.shape.m << "," << r.shape.n << "," << r.shape.k << ",";
    }
    csv << r.shape.samples << "," << r.threads << "," << r.backend << "," << r.seconds << ","
        << r.shape.flops() / r.seconds / 1e9 << "," << eigen_seconds(all, r) / r.seconds << ",";
    if (r.kernel_s >= 0) csv << r.convert_s << "," << r.kernel_s;
    csv << "," << r.error << "\n";
  }
}

void print_header(const Bench& bench) {
  std::printf(
      "GFLOP/s (lower quartile of calls timed one by one), and x = Eigen's time / this "
      "backend's, same shape and threads; bf16 "
      "columns: end to end, kernel only, conversion share, max |err| / max |C|\n");
  std::printf("%-34s thr    Eigen", "network layer product  m x n x k");
  for (const auto* lib : bench.libraries) {
    std::printf(" %15s", lib->name().c_str());
    if (lib->sbgemm() && bench.bf16)
      std::printf(" %15s %7s %5s %7s", "sbgemm", "kernel", "conv", "error");
  }
  if (bench.bf16) std::printf(" %15s %7s %5s %7s", "bf16 AVX-512", "kernel", "conv", "error");
  std::printf("\n");
}

struct GemmOptions {
  std::string csv_path = "gemm.csv";
  std::vector<int> batches{2048, 4096}, thread_counts{1, 2};
  // the paper's actor and the open-sea profile's critic (scenarios/ppo/open-sea.toml)
  std::vector<int> actor{94, 512, 256, 2}, critic{94, 256, 256, 1};
};

// Every product of both networks at every sample count and thread count, a row each.
void run_shapes(Bench& bench, const GemmOptions& o) {
  for (const int samples : o.batches) {
    for (const auto& [network, sizes] : {std::pair{"actor", o.actor}, {"critic", o.critic}}) {
      for (const GemmShape& shape : usv::bench::mlp_shapes(network, sizes, samples)) {
        for (const int threads : o.thread_counts) {
          const std::size_t first = bench.results.size();
          bench.run(shape, threads);
          print_row(bench.results, bench.results, first, bench.results.size(), shape_label(shape));
        }
      }
    }
  }
}

void print_sums(const std::vector<Result>& sums) {
  std::printf("one pass over all products of a network (sum of flops / sum of seconds):\n");
  for (std::size_t first = 0; first < sums.size();) {
    std::size_t end = first;
    while (end < sums.size() && sums[end].shape.network == sums[first].shape.network &&
           sums[end].shape.samples == sums[first].shape.samples &&
           sums[end].threads == sums[first].threads) {
      ++end;
    }
    print_row(sums, sums, first, end,
              sums[first].shape.network + " all, n=" + std::to_string(sums[first].shape.samples));
    first = end;
  }
}

void print_worst_errors(const std::vector<Result>& results) {
  std::vector<std::pair<std::string, double>> worst;  // per backend, in column order
  for (const Result& r : results) {
    if (r.backend == "Eigen") continue;
    auto it = std::find_if(worst.begin(), worst.end(),
                           [&](const auto& w) { return w.first == r.backend; });
    if (it == worst.end()) it = worst.insert(worst.end(), {r.backend, 0.0});
    it->second = std::max(it->second, r.error);
  }
  std::printf("largest max |err| / max |C| against Eigen float over all shapes:");
  for (const auto& [backend, error] : worst) std::printf(" %s %.1e;", backend.c_str(), error);
  std::printf("\n");
}

void save_csv(const std::string& path, const std::string& machine,
              const std::vector<Result>& results, const std::vector<Result>& sums) {
  std::ofstream csv(path);
  csv << "# " << machine << "\n";
  csv << "network,layer,product,m,n,k,samples,threads,backend,seconds_per_call,gflops,"
         "ratio_to_eigen,convert_seconds,kernel_seconds,max_rel_error\n";
  write_csv(csv, results, results);
  write_csv(csv, sums, sums);
  if (!csv) throw usv::InputError(path + ": write failed");
  std::printf("wrote %s\n", path.c_str());
}

void run_bench(Bench& bench, const GemmOptions& o) {
  const std::string machine = usv::bench::machine_description();
  std::printf("machine: %s\n", machine.c_str());
  const auto openblas = usv::bench::CblasLibrary::openblas();
  const auto blis = usv::bench::CblasLibrary::blis();
  for (const auto* lib : {&openblas, &blis}) {
    std::printf("%s: %s\n", lib->name().c_str(), lib->description().c_str());
    if (lib->present()) bench.libraries.push_back(lib);
  }
  bench.bf16 = usv::bench::bf16_gemm_supported();
  std::printf("bf16 AVX-512 kernel: %s\n",
              bench.bf16 ? "AVX-512 BF16 present, runs (inputs rounded from float each call)"
                         : "absent (the CPU lacks AVX-512 BF16)");
  print_header(bench);
  run_shapes(bench, o);
  const std::vector<Result> sums = learner_sums(bench.results);
  print_sums(sums);
  print_worst_errors(bench.results);
  save_csv(o.csv_path, machine, bench.results, sums);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"GEMM backends at the learner's shapes (docs/benchmarks.md)"};
  GemmOptions o;
  Bench bench;
  app.add_option("--csv", o.csv_path, "CSV output path")->capture_default_str();
  app.add_option("--seconds", bench.seconds, "time per one-thread cell (2-thread cells: a quarter)")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  app.add_option("--batches", o.batches, "sample counts n (columns of X)")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  app.add_option("--threads", o.thread_counts, "thread counts")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--actor", o.actor, "actor layer sizes")->check(CLI::Range(1, 8192));
  app.add_option("--critic", o.critic, "critic layer sizes")->check(CLI::Range(1, 8192));
  CLI11_PARSE(app, argc, argv);
  try {
    run_bench(bench, o);
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "bench_gemm: error: %s\n", error.what());
    return 2;
  } catch (const std::bad_alloc&) {
    usv::report_out_of_memory("bench_gemm");
    return 1;
  }
  return 0;
}
