# core/camera_model: projections through the shared camera model (included from CMakeLists.txt).
robostral_test(NAME camera_model_test SOURCES camera_model_test.cpp LIBS robostral_core LABEL unit TIMEOUT 60)
# core/frame_transform: tf's transforms of the camera mount, against the camera model.
robostral_test(NAME frame_transform_test SOURCES frame_transform_test.cpp LIBS robostral_core LABEL unit)
