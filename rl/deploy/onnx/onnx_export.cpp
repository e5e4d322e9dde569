// The policy as an ONNX graph through ONNX's own protobuf classes (Debian's libonnx-dev).
#include "onnx_export.hpp"

#include "usv/files.hpp"

#include <cstring>
#include <onnx/onnx_pb.h>
#include <sstream>

namespace usv::rl {
namespace {

using ONNX_NAMESPACE::GraphProto;
using ONNX_NAMESPACE::ModelProto;
using ONNX_NAMESPACE::NodeProto;
using ONNX_NAMESPACE::TensorProto;

void add_tensor(GraphProto& graph, const std::string& name, const float* values,
                std::initializer_list<std::int64_t> dims) {
  TensorProto* t = graph.add_initializer();
  t->set_name(name);
  t->set_data_type(TensorProto::FLOAT);
  std::int64_t count = 1;
  for (const std::int64_t d : dims) {
    t->add_dims(d);
    count *= d;
  }
  // raw_data is little-endian IEEE binary32, the policy file's own bytes
  t->set_raw_data(std::string(reinterpret_cast<const char*>(values),
                              static_cast<std::size_t>(count) * sizeof(float)));
}

NodeProto& add_node(GraphProto& graph, const std::string& op, std::vector<std::string> inputs,
                    const std::string& output) {
  NodeProto* n = graph.add_node();
  n->set_op_type(op);
  n->set_name(output);
  for (const std::string& in : inputs) n->add_input(in);
  n->add_output(output);
  return *n;
}

void set_io(ONNX_NAMESPACE::ValueInfoProto* v, const std::string& name, int width) {
  v->set_name(name);
  auto* tensor = v->mutable_type()->mutable_tensor_type();
  tensor->set_elem_type(TensorProto::FLOAT);
  tensor->mutable_shape()->add_dim()->set_dim_param("batch");
  tensor->mutable_shape()->add_dim()->set_dim_value(width);
}

std::string contract_text(const ObservationContract& c) {
  std::ostringstream s;
  s.precision(17);
  s << "rings";
  for (const double e : c.ring_elevations) s << ' ' << e;
  s << "; sectors " << c.sectors << "; beams " << c.beams << "; fan " << c.fan << "; spacing "
    << c.beam_spacing << "; max_range " << c.max_range << "; mount_height " << c.mount_height
    << "; action_period " << c.action_period << "; scale " << c.scale.goal_distance << ' '
    << c.scale.goal_bearing << ' ' << c.scale.surge << ' ' << c.scale.yaw_rate << ' '
    << c.scale.range;
  if (c.target_count > 0) {
    s << "; targets " << c.target_count << "; target_range " << c.target_range << "; tcpa_horizon "
      << c.target_tcpa_horizon << "; target_scale " << c.target_scale.range << ' '
      << c.target_scale.velocity << ' ' << c.target_scale.time;
  }
  return s.str();
}

}  // namespace

std::string onnx_model_bytes(const Policy& p) {
  ModelProto model;
  model.set_ir_version(8);  // IR version 8 (ONNX 1.10+), which opset 13 needs
  model.set_producer_name("usv-engine");
  model.set_producer_version("usv export --onnx");
  model.set_doc_string("usv-engine actor (docs/deployment.md#onnx)");
  auto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  const auto meta = [&model](const std::string& key, const std::string& value) {
    auto* m = model.add_metadata_props();
    m->set_key(key);
    m->set_value(value);
  };
  meta("scenario", p.scenario);
  meta("observation_layout", p.observation_layout);
  if (p.contract.present) meta("observation_contract", contract_text(p.contract));

  GraphProto& graph = *model.mutable_graph();
  graph.set_name("usv_actor");
  set_io(graph.add_input(), "observation", p.obs_dim());
  set_io(graph.add_output(), "action", p.action_dim());
  std::string x = "observation";
  if (p.normalizer.enabled) {
    const float bounds[2] = {-p.normalizer.clip, p.normalizer.clip};
    add_tensor(graph, "normalizer.mean", p.normalizer.mean.data(), {p.obs_dim()});
    add_tensor(graph, "normalizer.inv_std", p.normalizer.inv_std.data(), {p.obs_dim()});
    add_tensor(graph, "normalizer.low", &bounds[0], {});
    add_tensor(graph, "normalizer.high", &bounds[1], {});
    add_node(graph, "Sub", {x, "normalizer.mean"}, "centred");
    add_node(graph, "Mul", {"centred", "normalizer.inv_std"}, "scaled");
    add_node(graph, "Clip", {"scaled", "normalizer.low", "normalizer.high"}, "normalized");
    x = "normalized";
  }
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    const PolicyLayer& layer = p.layers[l];
    const std::string name = "layers." + std::to_string(l);
    add_tensor(graph, name + ".weight", layer.weight.data(),
               {layer.weight.rows(), layer.weight.cols()});
    add_tensor(graph, name + ".bias", layer.bias.data(), {layer.bias.size()});
    NodeProto& gemm =
        add_node(graph, "Gemm", {x, name + ".weight", name + ".bias"}, name + ".affine");
    auto* trans = gemm.add_attribute();  // y = x W^T + b with W as the file stores it
    trans->set_name("transB");
    trans->set_type(ONNX_NAMESPACE::AttributeProto::INT);
    trans->set_i(1);
    x = name + ".affine";
    if (l + 1 < p.layers.size()) {
      x = add_node(graph, "Relu", {x}, name + ".relu").output(0);
    } else if (p.spec.output == OutputActivation::kTanh) {
      x = add_node(graph, "Tanh", {x}, "policy_action").output(0);
    }
  }
  add_tensor(graph, "action_scale", p.action_scale.data(), {p.action_dim()});
  add_tensor(graph, "action_offset", p.action_offset.data(), {p.action_dim()});
  add_node(graph, "Mul", {x, "action_scale"}, "action_scaled");
  add_node(graph, "Add", {"action_scaled", "action_offset"}, "action");
  std::string bytes;
  model.SerializeToString(&bytes);
  return bytes;
}

void export_onnx(const Policy& policy, const std::string& path) {
  write_file_atomic(path, onnx_model_bytes(policy));
}

}  // namespace usv::rl
