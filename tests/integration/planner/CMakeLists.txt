# integration tests for planner/
robostral_test(NAME planner_http_test SOURCES planner_http_test.cpp
               LIBS robostral_planner PkgConfig::CPP_HTTPLIB OpenCV::imgproc nlohmann_json::nlohmann_json Threads::Threads
               LABEL integration TSAN TIMEOUT 180)
