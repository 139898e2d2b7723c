# drivers/camera: camera sources (V4L2, GStreamer, video file, image folder, ROS 2 image topic) and
# the camera loop.
robostral_library(robostral_drivers_camera
  SOURCES opencv_camera.cpp image_folder_camera.cpp camera_loop.cpp make_camera.cpp
          ros2_image_decode.cpp ros2_image_camera.cpp
  PUBLIC robostral_core robostral_drivers_dds OpenCV::core OpenCV::videoio
  PRIVATE OpenCV::imgcodecs OpenCV::imgproc)
