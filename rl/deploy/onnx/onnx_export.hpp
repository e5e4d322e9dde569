#pragma once
/// @file onnx_export.hpp
/// The actor of a policy file as an ONNX model (docs/deployment.md#onnx): input "observation"
/// [batch x obs_dim] raw as the env writes it, output "action" [batch x 2] (push, turn), with the
/// observation normalisation and the action mapping inside the graph, so ONNX Runtime, TensorRT
/// or a Jetson runs it as `usv eval` does (to float rounding: their kernels sum in their order).

#include "usvrl/policy/policy_file.hpp"

#include <string>

namespace usv::rl {

/// The ONNX opset the graph uses (ONNX 1.12 knows up to 17; 13 is what most runtimes take).
inline constexpr int kOnnxOpset = 13;

/// The serialized ModelProto of `policy`: Sub, Mul, Clip (normalisation, if enabled), one Gemm
/// per layer (initializers "layers.L.weight" [out x in] as in the policy file, "layers.L.bias"),
/// Relu between them and Tanh (or nothing) after the last, then Mul and Add (action mapping).
/// The scenario, layout and observation contract are in the model's metadata_props.
std::string onnx_model_bytes(const Policy& policy);

/// Writes onnx_model_bytes(policy) atomically to `path`.
void export_onnx(const Policy& policy, const std::string& path);

}  // namespace usv::rl
