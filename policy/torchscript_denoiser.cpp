// TorchScript backend on libtorch (policy/torchscript_denoiser.hpp). Every libtorch call is inside
// a try block: c10::Error never leaves this file.
#include "policy/torchscript_denoiser.hpp"

#include <ATen/Parallel.h>
#include <torch/cuda.h>
#include <torch/script.h>

#include <exception>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace robostral {

struct TorchScriptDenoiser::Impl {
  TorchScriptOptions options;
  torch::jit::script::Module module;
  torch::Device device{torch::kCPU};
  std::vector<torch::jit::IValue> inputs;  // [noisy, timestep, waypoint, robot, odometry, context, current]
};

namespace {

Status torch_error(const TorchScriptOptions& options, const std::exception& e) {
  std::string what = e.what();
  // libtorch appends a C++ backtrace to its messages; the first line says what went wrong.
  if (const auto eol = what.find('\n'); eol != std::string::npos) what.resize(eol);
  return Status(StatusCode::kInternal, "TorchScript model " + options.path + ": " + what);
}

// tools/policy/train.py stores what the model expects in this extra file. A model of another
// contract would fail only at its first call, so it is refused at load; a model without the file
// (hand-made, or another trainer's) is taken at its word.
constexpr const char* kMetadataFile = "robostral_policy.json";
constexpr const char* kContractFormat = "robostral-policy-model/2";

Status check_contract(const std::string& path, const std::string& metadata) {
  if (metadata.empty()) return Status::ok();
  const auto json = nlohmann::json::parse(metadata, nullptr, /*allow_exceptions=*/false);
  const std::string format = json.is_object() ? json.value("format", "") : "";
  if (format == kContractFormat) return Status::ok();
  return Status(StatusCode::kInvalidArgument,
                "TorchScript model " + path + " was trained for the I/O contract '" + format + "', not " +
                    kContractFormat + " (docs/policy.md): retrain it with tools/policy/train.py");
}

torch::Tensor tensor_of(const float* data, std::vector<std::int64_t> shape, const torch::Device& device) {
  return torch::from_blob(const_cast<float*>(data), shape, torch::kFloat32)
      .to(device, /*non_blocking=*/false,
          /*copy=*/true);
}

}  // namespace

bool TorchScriptDenoiser::available() {
  return true;
}

TorchScriptDenoiser::TorchScriptDenoiser(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TorchScriptDenoiser::~TorchScriptDenoiser() = default;

Result<std::unique_ptr<TorchScriptDenoiser>> TorchScriptDenoiser::load(const TorchScriptOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  try {
    if (options.threads > 0) at::set_num_threads(options.threads);
    if (options.device == "cuda") {
      if (!torch::cuda::is_available()) {
        return Status(StatusCode::kUnavailable,
                      "policy.diffusion.device is cuda but this libtorch has no usable "
                      "CUDA device; use cpu or install a CUDA build of libtorch");
      }
      impl->device = torch::Device(torch::kCUDA);
    } else if (options.device != "cpu") {
      return Status(StatusCode::kInvalidArgument,
                    "policy.diffusion.device must be cpu or cuda, got '" + options.device + "'");
    }
    torch::jit::ExtraFilesMap extra{{kMetadataFile, ""}};
    impl->module = torch::jit::load(options.path, impl->device, extra);
    if (Status s = check_contract(options.path, extra[kMetadataFile]); !s) return s;
    impl->module.eval();
    if (!impl->module.find_method("forward")) {
      return Status(StatusCode::kInvalidArgument, "TorchScript model " + options.path + " has no forward()");
    }
  } catch (const c10::Error& e) {
    return Status(StatusCode::kNotFound, "cannot load TorchScript model " + options.path +
                                             " (policy.diffusion.model_path): " +
                                             std::string(e.what_without_backtrace()).substr(0, 300));
  } catch (const std::exception& e) {
    return torch_error(options, e);
  }
  impl->inputs.resize(7);
  return std::unique_ptr<TorchScriptDenoiser>(new TorchScriptDenoiser(std::move(impl)));
}

Status TorchScriptDenoiser::condition(const DiffusionConditioning& c) {
  try {
    const auto& d = impl_->device;
    const std::int64_t h = c.image_height;
    const std::int64_t w = c.image_width;
    if (c.context_image.size() != static_cast<std::size_t>(3 * h * w) ||
        c.current_image.size() != static_cast<std::size_t>(3 * h * w)) {
      return Status(StatusCode::kInvalidArgument,
                    "conditioning images are not [3, " + std::to_string(h) + ", " + std::to_string(w) + "]");
    }
    impl_->inputs[2] = tensor_of(c.waypoint.data(), {1, 6}, d);
    impl_->inputs[3] = tensor_of(c.robot.data(), {1, static_cast<std::int64_t>(c.robot.size())}, d);
    impl_->inputs[4] = tensor_of(c.odometry.data(), {1, static_cast<std::int64_t>(c.odometry.size())}, d);
    impl_->inputs[5] = tensor_of(c.context_image.data(), {1, 3, h, w}, d);
    impl_->inputs[6] = tensor_of(c.current_image.data(), {1, 3, h, w}, d);
  } catch (const std::exception& e) {
    return torch_error(impl_->options, e);
  }
  return Status::ok();
}

Status TorchScriptDenoiser::forward(std::span<const float> noisy_actions, float timestep,
                                    std::span<float> out) {
  const auto n = static_cast<std::int64_t>(impl_->options.poses);
  if (noisy_actions.size() != static_cast<std::size_t>(3 * n) || out.size() != noisy_actions.size()) {
    return Status(StatusCode::kInternal, "denoiser: expected " + std::to_string(3 * n) + " action values");
  }
  try {
    torch::NoGradGuard no_grad;
    impl_->inputs[0] = tensor_of(noisy_actions.data(), {1, n, 3}, impl_->device);
    impl_->inputs[1] = tensor_of(&timestep, {1}, impl_->device);
    const torch::Tensor result =
        impl_->module.forward(impl_->inputs).toTensor().to(torch::kCPU, torch::kFloat32).contiguous();
    if (result.numel() != 3 * n) {
      return Status(StatusCode::kOutOfRange, "TorchScript model " + impl_->options.path + " returned " +
                                                 std::to_string(result.numel()) + " values, expected [1, " +
                                                 std::to_string(n) + ", 3]");
    }
    const float* data = result.data_ptr<float>();
    std::copy(data, data + 3 * n, out.begin());
  } catch (const std::exception& e) {
    return torch_error(impl_->options, e);
  }
  return Status::ok();
}

Status TorchScriptDenoiser::predict(std::span<const float> noisy_actions, int timestep,
                                    std::span<float> out) {
  return forward(noisy_actions, static_cast<float>(timestep), out);
}

}  // namespace robostral
