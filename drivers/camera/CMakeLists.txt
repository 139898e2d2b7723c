# drivers/camera: camera sources (V4L2, GStreamer, video file, image folder, ROS 2 image topic) and
# the camera loop. The sources on OpenCV's videoio and imgcodecs are built into
# librobostral_opencv_camera.so, which make_camera() opens only for them
# (drivers/camera/opencv_camera_library.hpp); robostral_drivers_opencv_camera holds the same classes
# for the tests that make them directly.
robostral_library(robostral_drivers_opencv_camera
  SOURCES opencv_camera.cpp image_folder_camera.cpp
  PUBLIC robostral_core OpenCV::core OpenCV::videoio
  PRIVATE OpenCV::imgcodecs OpenCV::imgproc)
set_target_properties(robostral_drivers_opencv_camera PROPERTIES POSITION_INDEPENDENT_CODE ON)
robostral_plugin(robostral_opencv_camera opencv_camera_plugin.cpp robostral_drivers_opencv_camera)

robostral_library(robostral_drivers_camera
  SOURCES camera_loop.cpp make_camera.cpp opencv_camera_library.cpp ros2_image_decode.cpp ros2_image_camera.cpp
          camera_info_intrinsics.cpp camera_info_reader.cpp
  PUBLIC robostral_core robostral_drivers_dds OpenCV::core
  PRIVATE OpenCV::imgproc)
target_compile_definitions(robostral_drivers_camera PRIVATE
                           ROBOSTRAL_OPENCV_CAMERA_BUILD_PATH="$<TARGET_FILE:robostral_opencv_camera>")
# Whatever can make a camera can open the library: build it with anything that links this.
add_dependencies(robostral_drivers_camera robostral_opencv_camera)
