# unit tests for planner/
robostral_test(NAME output_parser_test SOURCES output_parser_test.cpp LIBS robostral_planner LABEL unit)
robostral_test(NAME qwen_smart_resize_test SOURCES qwen_smart_resize_test.cpp LIBS robostral_planner LABEL unit)
robostral_test(NAME answer_validator_test SOURCES answer_validator_test.cpp LIBS robostral_planner LABEL unit)
robostral_test(NAME frame_history_test SOURCES frame_history_test.cpp
               LIBS robostral_planner OpenCV::imgproc OpenCV::imgcodecs LABEL unit)
robostral_test(NAME request_builder_test SOURCES request_builder_test.cpp
               LIBS robostral_planner OpenCV::imgproc nlohmann_json::nlohmann_json LABEL unit)
robostral_test(NAME planner_loop_test SOURCES planner_loop_test.cpp
               LIBS robostral_planner OpenCV::imgproc nlohmann_json::nlohmann_json LABEL unit TSAN)
robostral_test(NAME planner_config_test SOURCES planner_config_test.cpp LIBS robostral_config LABEL unit)
