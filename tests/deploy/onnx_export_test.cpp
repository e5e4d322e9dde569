// Tests rl/deploy/onnx (usv export --onnx): the model passes ONNX's checker and shape inference,
// its weights read back are the policy file's, and the graph computes the policy's actions.
#include "onnx_export.hpp"

#include "deploy/deploy_support.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <onnx/checker.h>
#include <onnx/onnx_pb.h>
#include <onnx/shape_inference/implementation.h>
#include <sstream>

namespace usv::test {
namespace {

using ONNX_NAMESPACE::ModelProto;
using ONNX_NAMESPACE::TensorProto;

std::vector<float> tensor_values(const TensorProto& t) {
  std::vector<float> v(t.raw_data().size() / sizeof(float));
  std::memcpy(v.data(), t.raw_data().data(), t.raw_data().size());
  return v;
}

// A minimal interpreter of the ops the exporter emits, on a [n x width] row-major batch, with
// float operations in the policy's own order (so it should reproduce Policy::act closely).
std::vector<float> run_graph(const ModelProto& model, const std::vector<float>& obs, int n) {
  std::map<std::string, std::vector<float>> values;
  std::map<std::string, std::vector<std::int64_t>> dims;
  for (const TensorProto& t : model.graph().initializer()) {
    values[t.name()] = tensor_values(t);
    dims[t.name()] = std::vector<std::int64_t>(t.dims().begin(), t.dims().end());
  }
  values["observation"] = obs;
  int width = static_cast<int>(obs.size()) / n;
  std::map<std::string, int> widths{{"observation", width}};
  for (const auto& node : model.graph().node()) {
    const std::vector<float>& x = values.at(node.input(0));
    const int w = widths.at(node.input(0));
    std::vector<float> y;
    int out_width = w;
    const std::string& op = node.op_type();
    if (op == "Gemm") {
      const std::vector<float>& W = values.at(node.input(1));
      const std::vector<float>& b = values.at(node.input(2));
      out_width = static_cast<int>(dims.at(node.input(1))[0]);
      y.resize(static_cast<std::size_t>(n) * out_width);
      for (int s = 0; s < n; ++s) {
        for (int o = 0; o < out_width; ++o) {
          float acc = b[o];
          for (int i = 0; i < w; ++i) acc += W[static_cast<std::size_t>(o) * w + i] * x[s * w + i];
          y[static_cast<std::size_t>(s) * out_width + o] = acc;
        }
      }
    } else {
      y = x;
      for (std::size_t k = 0; k < y.size(); ++k) {
        const int i = static_cast<int>(k % w);
        if (op == "Relu") y[k] = y[k] > 0 ? y[k] : 0;
        if (op == "Tanh") y[k] = std::tanh(y[k]);
        if (op == "Sub") y[k] -= values.at(node.input(1))[i];
        if (op == "Mul") y[k] *= values.at(node.input(1))[i];
        if (op == "Add") y[k] += values.at(node.input(1))[i];
        if (op == "Clip") {
          y[k] = std::max(values.at(node.input(1))[0], std::min(values.at(node.input(2))[0], y[k]));
        }
      }
    }
    values[node.output(0)] = y;
    widths[node.output(0)] = out_width;
  }
  return values.at("action");
}

TEST(OnnxExport, PassesTheCheckerAndHoldsThePolicy) {
  const ScenarioSpec scene = scenario("phase2");
  const rl::Policy policy = spread_policy(scene, 31);
  const fs::path dir = deploy_scratch("onnx");
  const std::string policy_path = (dir / "p.usvpol").string(),
                    onnx_path = (dir / "p.onnx").string();
  rl::save_policy(policy, policy_path);
  const CommandResult r = usv("export --onnx " + onnx_path + " --policy " + policy_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + onnx_path), std::string::npos) << r.output;

  ModelProto model;
  std::ifstream in(onnx_path, std::ios::binary);
  ASSERT_TRUE(model.ParseFromIstream(&in));
  EXPECT_NO_THROW(ONNX_NAMESPACE::checker::check_model(model));
  // strict shape inference: every node's output shape, and the declared output agrees
  EXPECT_NO_THROW(ONNX_NAMESPACE::shape_inference::InferShapes(
      model, ONNX_NAMESPACE::OpSchemaRegistry::Instance(),
      ONNX_NAMESPACE::ShapeInferenceOptions(true, 1, false)));
  std::map<std::string, std::vector<std::int64_t>> shapes;
  for (const auto& v : model.graph().value_info()) {
    std::vector<std::int64_t> d;
    for (const auto& dim : v.type().tensor_type().shape().dim()) {
      d.push_back(dim.has_dim_value() ? dim.dim_value() : -1);
    }
    shapes[v.name()] = d;
  }
  EXPECT_EQ(shapes.at("layers.0.relu"), (std::vector<std::int64_t>{-1, 512}));
  EXPECT_EQ(shapes.at("policy_action"), (std::vector<std::int64_t>{-1, 2}));
  const auto& out = model.graph().output(0).type().tensor_type().shape();
  EXPECT_EQ(out.dim(1).dim_value(), 2);
  EXPECT_EQ(out.dim(0).dim_param(), "batch");

  // the weights read back are the policy file's, bit for bit
  const rl::Policy file = rl::load_policy(policy_path);
  std::map<std::string, std::vector<float>> init;
  for (const TensorProto& t : model.graph().initializer()) init[t.name()] = tensor_values(t);
  for (std::size_t l = 0; l < file.layers.size(); ++l) {
    const std::string name = "layers." + std::to_string(l);
    const auto& w = init.at(name + ".weight");
    const auto& b = init.at(name + ".bias");
    ASSERT_EQ(w.size(), static_cast<std::size_t>(file.layers[l].weight.size()));
    EXPECT_EQ(std::memcmp(w.data(), file.layers[l].weight.data(), w.size() * 4), 0) << name;
    EXPECT_EQ(std::memcmp(b.data(), file.layers[l].bias.data(), b.size() * 4), 0) << name;
  }
  EXPECT_EQ(std::memcmp(init.at("normalizer.mean").data(), file.normalizer.mean.data(),
                        file.normalizer.mean.size() * 4),
            0);
  EXPECT_EQ(std::memcmp(init.at("normalizer.inv_std").data(), file.normalizer.inv_std.data(),
                        file.normalizer.inv_std.size() * 4),
            0);
  EXPECT_EQ(init.at("normalizer.high")[0], file.normalizer.clip);
  EXPECT_EQ(init.at("action_scale")[0], 0.5f);
  EXPECT_EQ(init.at("action_offset")[0], 0.5f);
  bool has_contract = false;
  for (const auto& m : model.metadata_props()) has_contract |= m.key() == "observation_contract";
  EXPECT_TRUE(has_contract);

  // and the graph computes the policy's actions
  const int n = 17;
  const std::vector<float> obs = random_observations(n, file.obs_dim(), 3);
  std::vector<float> expected(2 * n);
  file.act(obs.data(), n, expected.data());
  const std::vector<float> got = run_graph(model, obs, n);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], expected[k], 1e-5f) << k;

  EXPECT_NE(
      usv("export --onnx " + onnx_path + " --policy " + (dir / "none.usvpol").string()).exit_code,
      0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace usv::test
