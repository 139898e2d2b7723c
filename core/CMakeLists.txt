# core/: the value types every folder shares (docs/architecture.md).
robostral_library(robostral_core
  SOURCES status.cpp se2.cpp waypoint.cpp camera_model.cpp frame_transform.cpp frame_store.cpp image_codec.cpp plugin_library.cpp
  PUBLIC Eigen3::Eigen OpenCV::core
  PRIVATE OpenCV::calib3d JPEG::JPEG PNG::PNG ${CMAKE_DL_LIBS})
# The plugin libraries (core/plugin_library.hpp) link core's objects too (Status).
set_target_properties(robostral_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
