# Platforms driven over DDS, each against a fake robot on loopback DDS (one domain id per test
# case: 140..179).
robostral_test(NAME ros2_cmd_vel_test SOURCES ros2_cmd_vel_test.cpp
  LIBS robostral_platforms_ros2_cmd_vel LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME galaxea_r1_test SOURCES galaxea_r1_test.cpp
  LIBS robostral_platforms_galaxea_r1 LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME unitree_go2_test SOURCES unitree_go2_test.cpp
  LIBS robostral_platforms_unitree_go2 nlohmann_json::nlohmann_json LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME px4_test SOURCES px4_test.cpp
  LIBS robostral_platforms_px4 LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME dds_platforms_config_test SOURCES dds_platforms_config_test.cpp
  LIBS robostral_config LABEL integration TIMEOUT 60)
