// The `camera` section: where frames come from, and when the camera counts as faulty.
#pragma once

#include <string>

#include "core/camera_model.hpp"

namespace robostral {

// The topic `source: ros2` subscribes when neither camera.topic nor the platform names one.
inline constexpr const char* kDefaultRos2Topic = "/camera/image_raw/compressed";

struct CameraConfig {
  std::string source = "sim";  // sim | device | file | folder | gstreamer | ros2
  std::string name = "cam0";   // prefix of the stable frame ids the planner sends ("cam0/<capture-ns>")
  int width = 640;             // native resolution: every frame must have exactly this size
  int height = 480;
  double fps = 30.0;
  // source: device. A V4L2 path ("/dev/video0") or index ("0"); fourcc empty keeps the driver's.
  std::string device = "/dev/video0";
  std::string fourcc;
  // source: gstreamer. A pipeline ending in appsink, e.g. "v4l2src ! videoconvert ! appsink".
  std::string pipeline;
  // source: file (a video) or folder (images, taken in name order).
  std::string path;
  bool loop = false;  // file, folder: start again at the end instead of ending the stream
  // source: ros2. A ROS 2 image topic; empty takes the platform's camera (galaxea_r1: its head
  // camera), else kDefaultRos2Topic (daemon/config/camera_section.cpp resolves it).
  std::string topic;
  // compressed (sensor_msgs/CompressedImage, JPEG or PNG) | raw (sensor_msgs/Image, rgb8 or bgr8) |
  // auto: compressed when the topic ends in "/compressed" (image_transport's naming), else raw.
  std::string message = "auto";
  // Stamp frames with their header stamp when it is plausible (a header no older than this at
  // arrival: the publisher's clock is synchronised with ours); otherwise with the arrival time.
  // 0 always stamps the arrival time.
  double max_stamp_age_s = 0.5;
  // The same image for longer than this is a camera fault (a frozen driver); 0 disables the check.
  double frozen_timeout_s = 1.0;
  int max_read_failures = 3;      // this many failed reads in a row: the camera is lost
  double reopen_initial_s = 0.5;  // back-off before the first re-open, doubled after each failure
  double reopen_max_s = 8.0;      // the back-off never grows beyond this
  int store_frames = 16;          // frames kept in the frame store for the planner and policy
  // source: ros2 without camera.intrinsics in the file: how long the daemon waits at start-up for
  // the image topic's CameraInfo (camera_info_topic()) to take the intrinsics from; 0 never reads it.
  double camera_info_timeout_s = 3.0;
  // camera.intrinsics and camera.mount (daemon/config/camera_geometry_section.cpp): pixel ↔ floor.
  CameraGeometry geometry;
  bool intrinsics_in_file = false;  // the file has camera.intrinsics: they win over any CameraInfo
};

}  // namespace robostral
