#include "daemon/recording/recorded_config.hpp"

#include <nlohmann/json.hpp>

namespace robostral {

NLOHMANN_JSON_SERIALIZE_ENUM(OutputFormat, {{OutputFormat::kNative, "native"},
                                            {OutputFormat::kMolmo, "molmo"},
                                            {OutputFormat::kMolmo2, "molmo2"},
                                            {OutputFormat::kQwen25Vl, "qwen2.5-vl"},
                                            {OutputFormat::kQwen2Vl, "qwen2-vl"},
                                            {OutputFormat::kQwen3Vl, "qwen3-vl"}})
NLOHMANN_JSON_SERIALIZE_ENUM(MultiplePoints, {{MultiplePoints::kReject, "reject"},
                                              {MultiplePoints::kFirst, "first"},
                                              {MultiplePoints::kLast, "last"}})
NLOHMANN_JSON_SERIALIZE_ENUM(DifferentialStrategy, {{DifferentialStrategy::kCurvature, "curvature"},
                                                    {DifferentialStrategy::kTurnThenGo, "turn_then_go"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SchedulerKind, {{SchedulerKind::kDdpm, "ddpm"}, {SchedulerKind::kDdim, "ddim"}})
NLOHMANN_JSON_SERIALIZE_ENUM(BetaSchedule, {{BetaSchedule::kLinear, "linear"},
                                            {BetaSchedule::kCosine, "cosine"},
                                            {BetaSchedule::kSquaredCosine, "squaredcos_cap_v2"}})
NLOHMANN_JSON_SERIALIZE_ENUM(PredictionType,
                             {{PredictionType::kEpsilon, "epsilon"}, {PredictionType::kSample, "sample"}})
NLOHMANN_JSON_SERIALIZE_ENUM(ActionSteps, {{ActionSteps::kIncremental, "incremental"},
                                           {ActionSteps::kRelativeToT0, "relative_to_t0"}})
NLOHMANN_JSON_SERIALIZE_ENUM(TrackingLaw, {{TrackingLaw::kAuto, "auto"},
                                           {TrackingLaw::kHolonomic, "holonomic"},
                                           {TrackingLaw::kUnicycle, "unicycle"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SimKinematicsType, {{SimKinematicsType::kDiffDrive, "diff_drive"},
                                                 {SimKinematicsType::kMecanum, "mecanum"},
                                                 {SimKinematicsType::kSwerve, "swerve"}})

// The planner's fields that decide how an answer is read and validated (not the prompts, the
// server or its credentials: replay does not call a server).
struct RecordedPlanner {
  OutputFormat output_format = OutputFormat::kNative;
  MultiplePoints multiple_points = MultiplePoints::kFirst;
  int qwen_min_pixels = 0, qwen_max_pixels = 0, qwen_factor = 0;
  double max_abs_dx_m = 0, max_abs_dy_m = 0, max_abs_dtheta_rad = 0;
  int image_width = 0, image_height = 0;
  double min_period_s = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RecordedPlanner, output_format, multiple_points,
                                                qwen_min_pixels, qwen_max_pixels, qwen_factor, max_abs_dx_m,
                                                max_abs_dy_m, max_abs_dtheta_rad, image_width, image_height,
                                                min_period_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(CameraIntrinsics, width, height, fx, fy, cx, cy, distortion)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(CameraMount, height_m, pitch_rad, roll_rad, yaw_rad, x_m, y_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(CameraGeometry, intrinsics, mount, max_ground_range_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GeometricPolicyConfig, differential, position_tolerance_m,
                                                heading_tolerance_rad, turn_in_place_rad, bearing_gain,
                                                arrival_gain, max_waypoint_age_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SchedulerConfig, kind, beta_schedule, train_timesteps,
                                                beta_start, beta_end, prediction, clip_sample, clip_range,
                                                eta, inference_steps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(DiffusionConfig, model_path, device, threads, scheduler, seed,
                                                image_width, image_height, image_mean, image_std,
                                                action_scale, action_steps, deadline_s,
                                                output_velocity_tolerance)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PolicyConfig, kind, chunk_poses, horizon_s, limit_fraction,
                                                odometry_tolerance_s, geometric, diffusion)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(AxisLimits, max_velocity, max_acceleration, max_deceleration,
                                                max_jerk)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(HolonomicGains, k_x, k_y, k_theta)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(UnicycleGains, k_x, k_y, k_theta)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ControllerConfig, vx, vy, wz, max_wheel_speed_mps,
                                                max_steer_rate_rad_s, tracking_law, holonomic, unicycle,
                                                chunk_anchor_tolerance_s, use_gyro, feedback_timeout_s,
                                                missed_deadlines_fault, fault_retry_initial_s,
                                                fault_retry_max_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SimModulePosition, x_m, y_m)
// The simulated robot's kinematics (its dynamics and noise do not matter open loop).
struct RecordedSimKinematics {
  SimKinematicsType kinematics = SimKinematicsType::kMecanum;
  double track_m = 0, wheelbase_m = 0;
  std::vector<SimModulePosition> modules;
  double steer_min_rad = 0, steer_max_rad = 0, steer_rate_rad_s = 0, max_wheel_speed_mps = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RecordedSimKinematics, kinematics, track_m, wheelbase_m,
                                                modules, steer_min_rad, steer_max_rad, steer_rate_rad_s,
                                                max_wheel_speed_mps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PlatformCapabilities, name, holonomic, height_m, radius_m,
                                                camera_height_m, camera_pitch_rad)

}  // namespace robostral

namespace robostral::recording {

std::string recorded_config_json(const DaemonConfig& config, const PlatformCapabilities& capabilities,
                                 std::int64_t wall_minus_monotonic_ns) {
  const PlannerConfig& p = config.planner;
  const RecordedPlanner planner{p.output_format, p.multiple_points, p.qwen_min_pixels, p.qwen_max_pixels,
                                p.qwen_factor,   p.max_abs_dx_m,    p.max_abs_dy_m,    p.max_abs_dtheta_rad,
                                p.image_width,   p.image_height,    p.min_period_s};
  const SimPlatformConfig& s = config.platform.sim;
  const RecordedSimKinematics sim{
      s.kinematics,    s.track_m,       s.wheelbase_m,      s.modules,
      s.steer_min_rad, s.steer_max_rad, s.steer_rate_rad_s, s.max_wheel_speed_mps};
  nlohmann::json json = {
      {"format", RecordedConfig{}.format},
      {"platform", {{"type", config.platform.type}, {"name", config.platform.name}}},
      {"capabilities", capabilities},
      {"camera", {{"name", config.camera.name}, {"geometry", config.camera.geometry}}},
      {"planner", planner},
      {"policy", config.policy},
      {"controller", config.controller},
      {"rates", {{"control_hz", config.rt.control.rate_hz}, {"policy_hz", config.rt.policy.rate_hz}}},
      {"clock", {{"wall_minus_monotonic_ns", wall_minus_monotonic_ns}}}};
  if (config.platform.type == "sim") json["platform"]["sim"] = sim;
  return json.dump();
}

Result<RecordedConfig> parse_recorded_config(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object() || json.value("format", "") != RecordedConfig{}.format) {
    return Status(StatusCode::kInvalidArgument,
                  "/robostral/config is not a robostral recording configuration (format " +
                      RecordedConfig{}.format + ")");
  }
  RecordedConfig out;
  try {
    DaemonConfig& c = out.config;
    c.platform.type = json.at("platform").at("type").get<std::string>();
    c.platform.name = json.at("platform").value("name", c.platform.name);
    if (json.at("platform").contains("sim")) {
      const auto sim = json.at("platform").at("sim").get<RecordedSimKinematics>();
      c.platform.sim.kinematics = sim.kinematics;
      c.platform.sim.track_m = sim.track_m;
      c.platform.sim.wheelbase_m = sim.wheelbase_m;
      c.platform.sim.modules = sim.modules;
      c.platform.sim.steer_min_rad = sim.steer_min_rad;
      c.platform.sim.steer_max_rad = sim.steer_max_rad;
      c.platform.sim.steer_rate_rad_s = sim.steer_rate_rad_s;
      c.platform.sim.max_wheel_speed_mps = sim.max_wheel_speed_mps;
    }
    out.capabilities = json.at("capabilities").get<PlatformCapabilities>();
    c.camera.name = json.at("camera").value("name", c.camera.name);
    c.camera.geometry = json.at("camera").at("geometry").get<CameraGeometry>();
    const auto planner = json.at("planner").get<RecordedPlanner>();
    c.planner.output_format = planner.output_format;
    c.planner.multiple_points = planner.multiple_points;
    c.planner.qwen_min_pixels = planner.qwen_min_pixels;
    c.planner.qwen_max_pixels = planner.qwen_max_pixels;
    c.planner.qwen_factor = planner.qwen_factor;
    c.planner.max_abs_dx_m = planner.max_abs_dx_m;
    c.planner.max_abs_dy_m = planner.max_abs_dy_m;
    c.planner.max_abs_dtheta_rad = planner.max_abs_dtheta_rad;
    c.planner.image_width = planner.image_width;
    c.planner.image_height = planner.image_height;
    c.planner.min_period_s = planner.min_period_s;
    c.policy = json.at("policy").get<PolicyConfig>();
    c.controller = json.at("controller").get<ControllerConfig>();
    c.rt.control.rate_hz = json.at("rates").at("control_hz").get<double>();
    c.rt.policy.rate_hz = json.at("rates").at("policy_hz").get<double>();
    if (json.contains("clock")) {
      out.wall_minus_monotonic_ns = json.at("clock").value("wall_minus_monotonic_ns", std::int64_t{0});
    }
  } catch (const nlohmann::json::exception& e) {
    return Status(StatusCode::kInvalidArgument, std::string("/robostral/config: ") + e.what());
  }
  return out;
}

}  // namespace robostral::recording
