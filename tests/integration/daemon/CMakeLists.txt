# integration tests for daemon/: real processes.
add_test(NAME navd_check_config
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_config_test.sh $<TARGET_FILE:robostral-navd>
                 ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(navd_check_config PROPERTIES LABELS integration TIMEOUT 60)

# The independent MCAP reader (Foxglove's libraries from npm), installed into the build tree.
set(mcap_reader_dir ${CMAKE_CURRENT_BINARY_DIR}/mcap_reader)
add_test(NAME mcap_reader_install
         COMMAND sh -c "mkdir -p '${mcap_reader_dir}' && cp '${PROJECT_SOURCE_DIR}/tests/tools/mcap_reader/package.json' '${PROJECT_SOURCE_DIR}/tests/tools/mcap_reader/package-lock.json' '${PROJECT_SOURCE_DIR}/tests/tools/mcap_reader/read_mcap.mjs' '${mcap_reader_dir}/' && cd '${mcap_reader_dir}' && npm ci --no-audit --no-fund --loglevel=error")
set_tests_properties(mcap_reader_install PROPERTIES LABELS integration TIMEOUT 300 FIXTURES_SETUP mcap_reader)

robostral_test(NAME recording_readback_test SOURCES recording/recording_readback_test.cpp
               LIBS robostral_recording nlohmann_json::nlohmann_json LABEL integration FIXTURES mcap_reader)
target_compile_definitions(recording_readback_test PRIVATE ROBOSTRAL_MCAP_READER="${mcap_reader_dir}/read_mcap.mjs")

robostral_test(NAME runtime_sim_test SOURCES runtime/runtime_sim_test.cpp
               LIBS robostral_runtime robostral_sim_robot nlohmann_json::nlohmann_json LABEL integration TSAN)

robostral_test(NAME safe_stop_test SOURCES runtime/safe_stop_test.cpp LIBS robostral_runtime LABEL integration)

robostral_test(NAME navd_process_test SOURCES navd_process_test.cpp
               LIBS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::core Threads::Threads
               LABEL integration REALTIME TSAN TIMEOUT 180)
target_compile_definitions(navd_process_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>")
add_dependencies(navd_process_test robostral-navd)

# SIGTERM against a JetAuto board on a pty while a GStreamer camera's read blocks.
robostral_test(NAME navd_shutdown_test SOURCES navd_shutdown_test.cpp
               LIBS robostral_drivers_codecs PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json Threads::Threads util
               LABEL integration REALTIME TIMEOUT 180)
target_compile_definitions(navd_shutdown_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>")
add_dependencies(navd_shutdown_test robostral-navd)

# `camera.source: ros2` takes its intrinsics from the driver's CameraInfo (domains 181, 182, 183, 185).
robostral_test(NAME navd_camera_info_test SOURCES navd_camera_info_test.cpp
               LIBS robostral_drivers_dds robostral_recording nlohmann_json::nlohmann_json OpenCV::imgcodecs
                    OpenCV::core Threads::Threads
               LABEL integration TSAN TIMEOUT 180)
target_compile_definitions(navd_camera_info_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>")
add_dependencies(navd_camera_info_test robostral-navd)

# A recorded simulated episode: read back by Foxglove's reader, replayed, tampered with, and
# recorded into a directory that cannot be written.
robostral_test(NAME recorded_episode_test SOURCES recording/recorded_episode_test.cpp
               LIBS robostral_sim_episode_run robostral_replay nlohmann_json::nlohmann_json
               LABEL integration TIMEOUT 600 FIXTURES mcap_reader)
target_compile_definitions(recorded_episode_test PRIVATE ROBOSTRAL_MCAP_READER="${mcap_reader_dir}/read_mcap.mjs"
                                                         ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>")
add_dependencies(recorded_episode_test robostral-nav)
# A recorder whose writes stall 300 ms: the e-stop and a DDS robot's stream keep their bounds (domain 192).
# Not under TSan: its bounds are real time; record_writer_test covers the hand-off's races there.
robostral_test(NAME recorder_stall_test SOURCES recording/recorder_stall_test.cpp
               LIBS robostral_daemon_io robostral_platforms_galaxea_r1
               LABEL integration REALTIME TIMEOUT 120)
include(api/api.cmake)

robostral_test(NAME secrets_test SOURCES secrets_test.cpp
               LIBS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::core Threads::Threads
               LABEL integration REALTIME TSAN TIMEOUT 180)
target_compile_definitions(secrets_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>")
add_dependencies(secrets_test robostral-navd)

# The fault matrix (docs/faults.md): one daemon in simulation per fault, DDS domains 200-213.
robostral_test(NAME fault_matrix_test SOURCES fault_matrix_test.cpp
               LIBS robostral_sim_world robostral_drivers_dds robostral_recording nlohmann_json::nlohmann_json
               LABEL integration REALTIME TIMEOUT 300)
target_compile_definitions(fault_matrix_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>"
                                                     ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>")
add_dependencies(fault_matrix_test robostral-navd robostral-nav)

include(security/security.cmake)  # DDS Security (scripts/dds-security-certs), domains 225..230

# --version and the usage errors' exit code 2 of robostral-navd, robostral-nav and robostral-sim.
robostral_test(NAME command_line_test SOURCES command_line_test.cpp LABEL integration TIMEOUT 60)
target_compile_definitions(command_line_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>"
                                                     ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>"
                                                     ROBOSTRAL_SIM="$<TARGET_FILE:robostral-sim>"
                                                     ROBOSTRAL_VERSION="${PROJECT_VERSION}")
add_dependencies(command_line_test robostral-navd robostral-nav robostral-sim)

# `robostral-nav calibrate` on rendered chessboard views, and on folders it must refuse.
robostral_test(NAME nav_calibrate_test SOURCES nav_calibrate_test.cpp
               LIBS robostral_config OpenCV::calib3d OpenCV::imgproc LABEL integration TIMEOUT 120)
target_compile_definitions(nav_calibrate_test PRIVATE ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>")
add_dependencies(nav_calibrate_test robostral-nav)
