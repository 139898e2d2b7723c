# unit tests for drivers/
add_subdirectory(can)
add_subdirectory(codecs)
add_subdirectory(serial)
include(camera.cmake)
robostral_test(NAME cyclone_security_test SOURCES dds/cyclone_security_test.cpp LIBS robostral_drivers_dds LABEL unit)
