# unit tests for daemon/
robostral_test(NAME config_test SOURCES config/config_test.cpp LIBS robostral_config LABEL unit)
robostral_test(NAME systemd_notifier_test SOURCES service/systemd_notifier_test.cpp LIBS robostral_daemon_service
               LABEL unit)
robostral_test(NAME lifecycle_test SOURCES lifecycle/lifecycle_test.cpp LIBS robostral_daemon_service LABEL unit)
robostral_test(NAME logging_test SOURCES service/logging_test.cpp LIBS robostral_daemon_service LABEL unit)
robostral_test(NAME rate_limited_log_test SOURCES service/rate_limited_log_test.cpp LIBS robostral_daemon_service
               LABEL unit)
robostral_test(NAME shutdown_signals_test SOURCES service/shutdown_signals_test.cpp LIBS robostral_daemon_service
               LABEL unit)
robostral_test(NAME controller_section_test SOURCES config/controller_section_test.cpp LIBS robostral_config
               LABEL unit)
robostral_test(NAME platform_sim_section_test SOURCES config/platform_sim_section_test.cpp LIBS robostral_config
               LABEL unit)
robostral_test(NAME camera_ros2_section_test SOURCES config/camera_ros2_section_test.cpp LIBS robostral_config
               LABEL unit)
robostral_test(NAME api_command_checks_test SOURCES api/command_checks_test.cpp
               LIBS robostral_daemon_api nlohmann_json::nlohmann_json LABEL unit)
robostral_test(NAME api_section_test SOURCES config/api_section_test.cpp LIBS robostral_config LABEL unit)
robostral_test(NAME safety_section_test SOURCES config/safety_section_test.cpp LIBS robostral_config LABEL unit)
robostral_test(NAME mcap_reader_test SOURCES recording/mcap_reader_test.cpp LIBS robostral_recording LABEL unit)
robostral_test(NAME record_writer_test SOURCES recording/record_writer_test.cpp LIBS robostral_recording_part
               LABEL unit TSAN)
robostral_test(NAME recording_section_test SOURCES config/recording_section_test.cpp LIBS robostral_config
               LABEL unit)
robostral_test(NAME dds_security_section_test SOURCES config/dds_security_section_test.cpp LIBS robostral_config
               LABEL unit)
robostral_test(NAME shipped_model_test SOURCES config/shipped_model_test.cpp LIBS robostral_runtime LABEL unit)
robostral_test(NAME camera_calibration_test SOURCES nav/camera_calibration_test.cpp
               LIBS robostral_camera_calibration robostral_config OpenCV::calib3d OpenCV::imgproc LABEL unit)
# The seam's side in a build without the simulator (daemon/simulation/no_simulation_mode.cpp).
robostral_test(NAME no_simulation_mode_test SOURCES simulation/no_simulation_mode_test.cpp
               LIBS robostral_no_simulation_mode LABEL unit)
