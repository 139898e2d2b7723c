// Conditioning, sampling and conversion of the diffusion policy (policy/diffusion_policy.hpp).
#include "policy/diffusion_policy.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "policy/chunk_motion.hpp"
#include "policy/reanchor.hpp"

namespace robostral {

Result<std::unique_ptr<DiffusionPolicy>> DiffusionPolicy::create(
    const PolicyConfig& config, const MotionLimits& limits, const RobotDescription& robot,
    std::optional<CameraModel> camera, std::unique_ptr<Denoiser> denoiser, const Clock& clock) {
  if (!denoiser) return Status(StatusCode::kInvalidArgument, "diffusion policy without a denoiser");
  auto scheduler = NoiseScheduler::create(config.diffusion.scheduler);
  if (!scheduler) return scheduler.status();
  if (config.chunk_poses < 1 || config.chunk_poses > static_cast<int>(ActionChunk::kMaxPoses)) {
    return Status(StatusCode::kInvalidArgument,
                  "policy.chunk_poses must be in 1.." + std::to_string(ActionChunk::kMaxPoses));
  }
  if (config.diffusion.image_width < 1 || config.diffusion.image_height < 1) {
    return Status(StatusCode::kInvalidArgument, "policy.diffusion.image_width/image_height must be positive");
  }
  return std::unique_ptr<DiffusionPolicy>(new DiffusionPolicy(
      config, limits, robot, std::move(camera), std::move(denoiser), clock, std::move(*scheduler)));
}

DiffusionPolicy::DiffusionPolicy(const PolicyConfig& config, const MotionLimits& limits,
                                 const RobotDescription& robot, std::optional<CameraModel> camera,
                                 std::unique_ptr<Denoiser> denoiser, const Clock& clock,
                                 NoiseScheduler scheduler)
    : config_(config),
      limits_(limits),
      robot_(robot),
      camera_(std::move(camera)),
      denoiser_(std::move(denoiser)),
      clock_(clock),
      poses_(static_cast<std::size_t>(config.chunk_poses)),
      step_(seconds(config.horizon_s) / config.chunk_poses),
      sampler_(std::move(scheduler), 3 * static_cast<std::size_t>(config.chunk_poses)),
      rng_(config.diffusion.seed),
      frame_tensor_(config.diffusion.image_width, config.diffusion.image_height, config.diffusion.image_mean,
                    config.diffusion.image_std),
      x_(3 * static_cast<std::size_t>(config.chunk_poses)) {
  conditioning_.image_width = config.diffusion.image_width;
  conditioning_.image_height = config.diffusion.image_height;
}

Status DiffusionPolicy::build_conditioning(const PolicyInput& input, Timestamp t0) {
  const Waypoint& wp = *input.waypoint;
  DiffusionConditioning& c = conditioning_;
  const int width = camera_ ? camera_->intrinsics().width : input.context_frame->image.cols;
  const int height = camera_ ? camera_->intrinsics().height : input.context_frame->image.rows;
  const bool visible = wp.mode == WaypointMode::kPoint && std::isfinite(wp.u_px) && std::isfinite(wp.v_px) &&
                       wp.u_px >= 0.0 && wp.v_px >= 0.0 && wp.u_px < width && wp.v_px < height;
  c.waypoint = {visible ? 1.0f : 0.0f,
                visible ? static_cast<float>(wp.u_px / width) : 0.0f,
                visible ? static_cast<float>(wp.v_px / height) : 0.0f,
                static_cast<float>(wp.dx_m),
                static_cast<float>(wp.dy_m),
                static_cast<float>(wrap_angle(wp.dtheta_rad))};
  c.robot = {static_cast<float>(robot_.height_m), static_cast<float>(robot_.radius_m),
             static_cast<float>(limits_.vx.max_velocity),
             robot_.holonomic ? static_cast<float>(limits_.vy.max_velocity) : 0.0f,
             static_cast<float>(limits_.wz.max_velocity)};
  auto delta = odometry_delta(*input.history, wp.context_time, t0, seconds(config_.odometry_tolerance_s));
  if (!delta) return delta.status();
  const Twist2& v = input.base.twist;
  c.odometry = {static_cast<float>(delta->x),
                static_cast<float>(delta->y),
                static_cast<float>(delta->theta),
                static_cast<float>(v.vx),
                robot_.holonomic ? static_cast<float>(v.vy) : 0.0f,
                static_cast<float>(v.wz)};
  if (Status s = frame_tensor_.convert(input.context_frame->image, c.context_image); !s) {
    return Status(s.code(), "context frame " + std::to_string(input.context_frame->id) + ": " + s.message());
  }
  if (Status s = frame_tensor_.convert(input.current_frame->image, c.current_image); !s) {
    return Status(s.code(), "current frame " + std::to_string(input.current_frame->id) + ": " + s.message());
  }
  return Status::ok();
}

Status DiffusionPolicy::plan(const PolicyInput& input, ActionChunk& out) {
  // Backends may throw (libtorch does); nothing may cross into the policy loop.
  try {
    return run(input, out);
  } catch (const std::exception& e) {
    return Status(StatusCode::kInternal, std::string("diffusion backend threw: ") + e.what());
  } catch (...) {
    return Status(StatusCode::kInternal, "diffusion backend threw a non-standard exception");
  }
}

Status DiffusionPolicy::run(const PolicyInput& input, ActionChunk& out) {
  if (input.waypoint == nullptr || input.waypoint->mode == WaypointMode::kStop) {
    return Status(StatusCode::kInvalidArgument,
                  "the diffusion policy plans point and displacement waypoints only");
  }
  if (input.history == nullptr) return Status(StatusCode::kInternal, "no odometry history");
  if (!input.current_frame) return Status(StatusCode::kUnavailable, "no current frame yet");
  if (!input.context_frame) {
    return Status(StatusCode::kUnavailable, "context frame " +
                                                std::to_string(input.waypoint->context_frame_id) +
                                                " is no longer in the frame store (raise its capacity)");
  }
  const Timestamp deadline = input.now + seconds(config_.diffusion.deadline_s);
  const Timestamp t0 = input.current_frame->capture_time;
  if (Status s = build_conditioning(input, t0); !s) return s;
  if (Status s = denoiser_->condition(conditioning_); !s) return s;
  rng_.fill(x_);
  if (Status s = sampler_.sample(*denoiser_, x_, rng_, &clock_, deadline); !s) return s;
  to_chunk(x_, t0, out);
  return validate_chunk(out, limits_, robot_.holonomic, config_.diffusion.output_velocity_tolerance);
}

void DiffusionPolicy::to_chunk(std::span<const float> steps, Timestamp t0, ActionChunk& out) const {
  const auto& scale = config_.diffusion.action_scale;
  out.t0 = t0;
  out.dt = step_;
  out.count = std::min(poses_, steps.size() / 3);
  Pose2 pose = Pose2::identity();
  for (std::size_t i = 0; i < out.count; ++i) {
    Pose2 step{static_cast<double>(steps[3 * i]) * scale[0], static_cast<double>(steps[3 * i + 1]) * scale[1],
               wrap_angle(static_cast<double>(steps[3 * i + 2]) * scale[2])};
    if (config_.diffusion.action_steps == ActionSteps::kRelativeToT0) step = Pose2::between(pose, step);
    if (!robot_.holonomic) {
      Twist2 arc = step.log();
      arc.vy = 0.0;
      step = Pose2::exp(arc);
    }
    pose = pose * step;
    out.poses[i] = pose;
  }
}

}  // namespace robostral
