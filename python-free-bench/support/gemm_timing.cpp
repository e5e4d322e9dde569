#include "support/gemm_timing.hpp"

#include "support/bf16_gemm.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <vector>

namespace usv::bench {
namespace {

double seconds_of(const std::function<void()>& run, long long calls) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long long i = 0; i < calls; ++i) run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Eigen::MatrixXf uniform(int rows, int cols, std::mt19937& rng) {
  std::uniform_real_distribution<float> draw(-1.0f, 1.0f);
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = draw(rng);
  return m;
}

}  // namespace

const char* product_name(GemmProduct product) {
  switch (product) {
    case GemmProduct::kForward:
      return "fwd";
    case GemmProduct::kWeightGradient:
      return "wgrad";
    case GemmProduct::kInputGradient:
      return "igrad";
  }
  return "?";
}

std::vector<GemmShape> mlp_shapes(const std::string& network, const std::vector<int>& sizes,
                                  int samples) {
  std::vector<GemmShape> shapes;
  for (int l = 0; l + 1 < static_cast<int>(sizes.size()); ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    // pre = W[out x in] * X[in x s]; dW += delta[out x s] * X^T; delta_below = W^T * delta
    shapes.push_back({network, l, GemmProduct::kForward, out, samples, in, samples});
    shapes.push_back({network, l, GemmProduct::kWeightGradient, out, in, samples, samples});
    if (l > 0)
      shapes.push_back({network, l, GemmProduct::kInputGradient, in, samples, out, samples});
  }
  return shapes;
}

GemmOperands::GemmOperands(const GemmShape& s) : shape(s) {
  std::mt19937 rng(2025u + static_cast<unsigned>(s.m * 7 + s.n * 3 + s.k));
  // the layer's sizes: forward is m = out, k = in; wgrad m = out, n = in; igrad m = in, k = out
  const bool igrad = s.product == GemmProduct::kInputGradient;
  const int out = igrad ? s.k : s.m;
  const int in = igrad ? s.m : s.product == GemmProduct::kForward ? s.k : s.n;
  switch (s.product) {
    case GemmProduct::kForward:  // A = W [out x in], B = X [in x s]
      a = uniform(out, in, rng);
      b = uniform(in, s.samples, rng);
      break;
    case GemmProduct::kWeightGradient:  // A = delta [out x s], B = X [in x s] transposed
      a = uniform(out, s.samples, rng);
      b = uniform(in, s.samples, rng);
      trans_b = accumulate = true;
      break;
    case GemmProduct::kInputGradient:  // A = W [out x in] transposed, B = delta [out x s]
      a = uniform(out, in, rng);
      b = uniform(out, s.samples, rng);
      trans_a = true;
      break;
  }
  c = Eigen::MatrixXf::Zero(s.m, s.n);
}

void eigen_gemm(GemmOperands& x) {
  switch (x.shape.product) {
    case GemmProduct::kForward:
      x.c.noalias() = x.a * x.b;
      break;
    case GemmProduct::kWeightGradient:
      x.c.noalias() += x.a * x.b.transpose();
      break;
    case GemmProduct::kInputGradient:
      x.c.noalias() = x.a.transpose() * x.b;
      break;
  }
}

void cblas_gemm(CblasSgemm sgemm, GemmOperands& x) {
  const GemmShape& s = x.shape;
  sgemm(kCblasColMajor, x.trans_a ? kCblasTrans : kCblasNoTrans,
        x.trans_b ? kCblasTrans : kCblasNoTrans, s.m, s.n, s.k, 1.0f, x.a.data(),
        static_cast<int>(x.a.rows()), x.b.data(), static_cast<int>(x.b.rows()),
        x.accumulate ? 1.0f : 0.0f, x.c.data(), s.m);
}

double seconds_per_call(const std::function<void()>& run, double seconds) {
  seconds_of(run, 1);  // warm-up: page faults, packing buffers, worker threads
  std::vector<double> calls;
  for (double total = 0; total < seconds || calls.size() < 5; total += calls.back()) {
    calls.push_back(seconds_of(run, 1));
  }
  std::nth_element(calls.begin(), calls.begin() + calls.size() / 4, calls.end());
  return calls[calls.size() / 4];
}

Bf16Timing time_bf16_kernel(GemmOperands& x, const Eigen::MatrixXf& reference, double seconds) {
  const GemmShape& s = x.shape;
  std::vector<std::uint32_t> a(bf16_packed_a_words(s.m, s.k)), b(bf16_packed_b_words(s.k, s.n));
  const auto pack = [&] {
    bf16_pack_a(x.a.data(), static_cast<int>(x.a.rows()), x.trans_a, s.m, s.k, a.data());
    bf16_pack_b(x.b.data(), static_cast<int>(x.b.rows()), x.trans_b, s.k, s.n, b.data());
  };
  const auto kernel = [&] {
    bf16_gemm_packed(a.data(), b.data(), s.m, s.n, s.k, x.c.data(), s.m, x.accumulate);
  };
  Bf16Timing t;
  t.max_relative_error = max_relative_error(x, reference, [&](GemmOperands&) {
    pack();
    kernel();
  });
  t.convert_s = seconds_per_call(pack, seconds / 2);
  t.kernel_s = seconds_per_call(kernel, seconds);
  return t;
}

Bf16Timing time_sbgemm(CblasSbgemm sbgemm, GemmOperands& x, const Eigen::MatrixXf& reference,
                       double seconds) {
  const GemmShape& s = x.shape;
  std::vector<std::uint16_t> a(x.a.size()), b(x.b.size());
  const auto convert = [&] {
    bf16_convert(x.a.data(), a.data(), a.size());
    bf16_convert(x.b.data(), b.data(), b.size());
  };
  const auto kernel = [&] {
    sbgemm(kCblasColMajor, x.trans_a ? kCblasTrans : kCblasNoTrans,
           x.trans_b ? kCblasTrans : kCblasNoTrans, s.m, s.n, s.k, 1.0f, a.data(),
           static_cast<int>(x.a.rows()), b.data(), static_cast<int>(x.b.rows()),
           x.accumulate ? 1.0f : 0.0f, x.c.data(), s.m);
  };
  Bf16Timing t;
  t.max_relative_error = max_relative_error(x, reference, [&](GemmOperands&) {
    convert();
    kernel();
  });
  t.convert_s = seconds_per_call(convert, seconds / 2);
  t.kernel_s = seconds_per_call(kernel, seconds);
  return t;
}

}  // namespace usv::bench
