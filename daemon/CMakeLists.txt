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
    config/dds_platform_sections.cpp
    config/rt_section.cpp
    config/recording_section.cpp
  PUBLIC robostral_core yaml-cpp)

robostral_library(robostral_daemon_service
  SOURCES lifecycle/lifecycle.cpp service/systemd_notifier.cpp service/shutdown_signals.cpp
          service/rate_limited_log.cpp
  PUBLIC robostral_core PkgConfig::SYSTEMD spdlog::spdlog)

robostral_library(robostral_recording
  SOURCES recording/ros2_cdr_messages.cpp recording/mcap_writer.cpp recording/recorder.cpp
  PUBLIC robostral_core)

robostral_library(robostral_runtime
  SOURCES runtime/runtime.cpp runtime/sim_scheduler.cpp runtime/make_runtime_policy.cpp runtime/runtime_threads.cpp runtime/make_platform.cpp
  PUBLIC robostral_config robostral_daemon_service robostral_controllers robostral_planner robostral_policy_torch
         robostral_drivers_camera robostral_platforms_sim robostral_platforms_jetauto robostral_platforms_odrive_diff
         robostral_platforms_agilex robostral_platforms_galaxea_r1 robostral_platforms_ros2_cmd_vel
         robostral_platforms_unitree_go2 robostral_platforms_px4)

robostral_library(robostral_sim_harness
  SOURCES sim/expert_server.cpp sim/episode_runner.cpp
  PUBLIC robostral_runtime robostral_platforms_sim robostral_platforms_sim_world robostral_platforms_sim_render
         robostral_platforms_sim_expert
  PRIVATE PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json OpenCV::imgcodecs)

robostral_library(robostral_daemon_io
  SOURCES io/daemon_io.cpp io/make_io_parts.cpp
  PUBLIC robostral_runtime robostral_drivers_dds)

add_executable(robostral-navd navd_main.cpp navd.cpp)
target_link_libraries(robostral-navd PRIVATE robostral_options robostral_daemon_io CLI11::CLI11)
install(TARGETS robostral-navd RUNTIME DESTINATION bin)

add_executable(robostral-nav nav/nav_main.cpp nav/eval_command.cpp)
target_link_libraries(robostral-nav PRIVATE robostral_options robostral_sim_harness CLI11::CLI11
                                            nlohmann_json::nlohmann_json)
install(TARGETS robostral-nav RUNTIME DESTINATION bin)
