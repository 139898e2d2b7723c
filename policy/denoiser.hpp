// The denoiser: the network of the diffusion policy behind one interface, so the sampler does not
// know the backend (TorchScript here; ONNX or TensorRT could follow). The I/O contract is in
// docs/policy.md: per chunk the conditioning (waypoint, robot and its limits, motion, two frames), per
// sampler step the noisy actions [N, 3] and the training timestep, out the prediction [N, 3].
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/status.hpp"

namespace robostral {

struct DiffusionConditioning {
  // (visible, u / width, v / height, dx, dy, dθ): u, v normalised to the context image; visible = 1
  // for a point waypoint whose pixel lies in the image, else 0 with u = v = 0.
  std::array<float, 6> waypoint{};
  // (height, radius) in m; the maximum (vx, vy, ωz), vy = 0 on a robot that cannot move sideways.
  std::array<float, 5> robot{};
  // The base now relative to the base at the context frame (x, y, θ), then its body velocity now
  // (vx, vy, ωz): the chunk starts from it.
  std::array<float, 6> odometry{};
  int image_width = 0;
  int image_height = 0;
  std::vector<float> context_image;  // [3, H, W], RGB, normalised (docs/policy.md)
  std::vector<float> current_image;
};

class Denoiser {
 public:
  virtual ~Denoiser() = default;
  // Once per chunk, before the sampler's steps. A backend may copy or convert what it needs.
  virtual Status condition(const DiffusionConditioning& conditioning) = 0;
  // One network evaluation at training timestep `timestep`: noisy actions [N·3] → output [N·3].
  virtual Status predict(std::span<const float> noisy_actions, int timestep, std::span<float> out) = 0;
};

}  // namespace robostral
