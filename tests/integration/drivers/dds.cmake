# DDS layer tests (drivers/dds): loopback DDS, one domain id per test case (100..139 and 63; bench_dds
# uses 199).
robostral_test(NAME dds_layer_test SOURCES dds_layer_test.cpp
  LIBS robostral_drivers_dds LABEL integration TSAN TIMEOUT 120)
robostral_test(NAME dds_messages_test SOURCES dds_messages_test.cpp
  LIBS robostral_drivers_dds LABEL integration TIMEOUT 120)
# The ROS 2 image topic camera (drivers/camera/ros2_image_camera): domains 150..159.
robostral_test(NAME ros2_camera_test SOURCES ros2_camera_test.cpp
  LIBS robostral_drivers_camera robostral_drivers_dds OpenCV::imgcodecs LABEL integration TSAN TIMEOUT 120)
