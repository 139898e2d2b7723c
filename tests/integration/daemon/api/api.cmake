# The daemon's DDS API on loopback DDS (domains 164..169, 173..179, 61, 62, 64 and 65) and the command line against
# a running robostral-navd.
robostral_test(NAME daemon_api_sim_test SOURCES api/daemon_api_sim_test.cpp
               LIBS robostral_daemon_api robostral_recording robostral_sim_robot nlohmann_json::nlohmann_json
                    OpenCV::core
               LABEL integration TIMEOUT 180)
robostral_test(NAME daemon_api_threads_test SOURCES api/daemon_api_threads_test.cpp
               LIBS robostral_daemon_io robostral_sim_robot nlohmann_json::nlohmann_json
               LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME nav_cli_test SOURCES nav_cli_test.cpp
               LIBS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::core Threads::Threads
               LABEL integration REALTIME TIMEOUT 240)
target_compile_definitions(nav_cli_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>"
                                                ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>")
add_dependencies(nav_cli_test robostral-navd robostral-nav)
# Two daemons with api.namespace robot1 and robot2 on domain 64; robostral-nav --namespace reaches its own.
robostral_test(NAME nav_namespace_test SOURCES nav_namespace_test.cpp
               LIBS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::core Threads::Threads
               LABEL integration REALTIME TIMEOUT 120)
target_compile_definitions(nav_namespace_test PRIVATE ROBOSTRAL_NAVD="$<TARGET_FILE:robostral-navd>"
                                                      ROBOSTRAL_NAV="$<TARGET_FILE:robostral-nav>")
add_dependencies(nav_namespace_test robostral-navd robostral-nav)
