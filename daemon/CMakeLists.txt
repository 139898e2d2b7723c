# daemon/: the process. Configuration, lifecycle, thread wiring, command-line tools.
robostral_library(robostral_config
  SOURCES
    config/config_node.cpp
    config/load_config.cpp
    config/platform_section.cpp
    config/camera_section.cpp
    config/camera_geometry_section.cpp
    config/planner_section.cpp
    config/policy_section.cpp
    config/controller_section.cpp
    config/dds_section.cpp
    config/dds_security_section.cpp
    config/dds_platform_sections.cpp
    config/rt_section.cpp
    config/recording_section.cpp
    config/api_section.cpp
    config/simulation_section.cpp
    config/safety_section.cpp
    config/consistency_checks.cpp
    config/shipped_model.cpp
  PUBLIC robostral_core robostral_drivers_codecs yaml-cpp)
# The source tree's copy of the shipped model, for a daemon run from the build tree.
target_compile_definitions(robostral_config PRIVATE
                           ROBOSTRAL_SOURCE_TREE_MODEL="${PROJECT_SOURCE_DIR}/models/policy/model.pt")

robostral_library(robostral_daemon_service
  SOURCES lifecycle/lifecycle.cpp service/systemd_notifier.cpp service/shutdown_signals.cpp
          service/rate_limited_log.cpp service/logging.cpp service/command_line.cpp
  PUBLIC robostral_core PkgConfig::SYSTEMD spdlog::spdlog CLI11::CLI11)
target_compile_definitions(robostral_daemon_service PRIVATE ROBOSTRAL_VERSION="${PROJECT_VERSION}")

robostral_library(robostral_recording
  SOURCES recording/ros2_cdr_messages.cpp recording/mcap_writer.cpp recording/recorder.cpp
          recording/mcap_reader.cpp recording/ros2_cdr_decoders.cpp
  PUBLIC robostral_core)

robostral_library(robostral_runtime
  SOURCES runtime/runtime.cpp runtime/sim_scheduler.cpp runtime/make_runtime_policy.cpp runtime/runtime_threads.cpp runtime/make_platform.cpp
          runtime/safe_stop.cpp runtime/dds_context.cpp runtime/camera_info_at_start.cpp
  PUBLIC robostral_config robostral_daemon_service robostral_controllers robostral_planner robostral_policy
         robostral_drivers_camera robostral_sim_robot robostral_platforms_jetauto robostral_platforms_odrive_diff
         robostral_platforms_agilex robostral_platforms_galaxea_r1 robostral_platforms_ros2_cmd_vel
         robostral_platforms_unitree_go2 robostral_platforms_px4)

# The io thread's recorder and `robostral-nav replay` (daemon/recording/recording_part.hpp, replay.hpp).
robostral_library(robostral_recording_part
  SOURCES recording/recorded_config.cpp recording/recording_part.cpp recording/record_writer.cpp
  PUBLIC robostral_runtime robostral_recording robostral_drivers_dds
  PRIVATE nlohmann_json::nlohmann_json)
robostral_library(robostral_replay
  SOURCES recording/replay.cpp
  PUBLIC robostral_recording_part
  PRIVATE nlohmann_json::nlohmann_json)

# The DDS API: commands in, odometry, plan, waypoint, status and diagnostics out (daemon/api).
robostral_library(robostral_daemon_api
  SOURCES api/command_checks.cpp api/diagnostics.cpp api/ros_api_messages.cpp api/status_report.cpp
          api/daemon_api.cpp
  PUBLIC robostral_runtime robostral_drivers_dds
  PRIVATE nlohmann_json::nlohmann_json)

robostral_library(robostral_daemon_io
  SOURCES io/daemon_io.cpp io/make_io_parts.cpp
  PUBLIC robostral_runtime robostral_drivers_dds robostral_daemon_api robostral_recording_part)

# The daemon's one seam to the simulator (daemon/simulation/simulation_mode.hpp, docs/simulation.md):
# robostral-navd links sim/mode's make_simulation_mode, or, configured with -DROBOSTRAL_SIMULATOR=OFF
# for a robot's package, this one, which refuses simulation.enabled and links no simulator code.
robostral_library(robostral_no_simulation_mode
  SOURCES simulation/no_simulation_mode.cpp
  PUBLIC robostral_runtime robostral_drivers_dds)

robostral_executable(robostral-navd navd_main.cpp navd.cpp)
target_link_libraries(robostral-navd PRIVATE robostral_daemon_io CLI11::CLI11)
if(ROBOSTRAL_SIMULATOR)
  target_link_libraries(robostral-navd PRIVATE robostral_sim_mode)
else()
  target_link_libraries(robostral-navd PRIVATE robostral_no_simulation_mode)
endif()
install(TARGETS robostral-navd RUNTIME DESTINATION bin COMPONENT navd)

# robostral-nav, the operator's tool; its DDS API client is also the soak's (sim/commands/soak).
robostral_library(robostral_api_client
  SOURCES nav/api_client.cpp
  PUBLIC robostral_daemon_api robostral_drivers_dds nlohmann_json::nlohmann_json)
# `robostral-nav calibrate`'s chessboard calibration (daemon/nav/camera_calibration.hpp); OpenMP for
# omp_set_num_threads only: it keeps LAPACK's OpenMP team from spinning through a calibration.
find_package(OpenMP REQUIRED COMPONENTS CXX)
robostral_library(robostral_camera_calibration
  SOURCES nav/camera_calibration.cpp
  PUBLIC robostral_core OpenCV::core
  PRIVATE OpenCV::calib3d OpenCV::imgproc OpenMP::OpenMP_CXX)
robostral_executable(robostral-nav nav/nav_main.cpp nav/replay_command.cpp nav/api_commands.cpp
                                   nav/calibrate_command.cpp)
target_link_libraries(robostral-nav PRIVATE robostral_api_client robostral_replay robostral_daemon_service CLI11::CLI11
                                            nlohmann_json::nlohmann_json robostral_camera_calibration robostral_config)
install(TARGETS robostral-nav RUNTIME DESTINATION bin COMPONENT tools)
