# unit tests for drivers/camera and its frame store (included from this folder's CMakeLists.txt)
robostral_test(NAME camera_loop_test SOURCES camera_loop_test.cpp LIBS robostral_drivers_camera LABEL unit)
robostral_test(NAME camera_sources_test SOURCES camera_sources_test.cpp
               LIBS robostral_drivers_camera robostral_drivers_opencv_camera OpenCV::imgcodecs OpenCV::videoio
               LABEL unit)
robostral_test(NAME camera_frame_store_test SOURCES camera_frame_store_test.cpp LIBS robostral_core LABEL unit TSAN)
robostral_test(NAME camera_config_test SOURCES camera_config_test.cpp LIBS robostral_config LABEL unit)
robostral_test(NAME camera_info_intrinsics_test SOURCES camera_info_intrinsics_test.cpp
               LIBS robostral_drivers_camera LABEL unit)
