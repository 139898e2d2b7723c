# drivers/dds: DDS without ROS. The ROS 2 / Unitree / PX4 message types compiled by Cyclone's idlc
# (final extensibility, no type information, XCDR1: what rmw_cyclonedds puts on the wire), and a
# small C++ layer over Cyclone's C API: participant, QoS profiles, typed readers and writers, the io
# loop. Cyclone's package config provides idlc_generate; on Debian it finds /usr/bin/idlc itself.
find_package(CycloneDDS REQUIRED CONFIG)

set(ROBOSTRAL_DDS_IDL
  idl/builtin_interfaces.idl
  idl/std_msgs.idl
  idl/geometry_msgs.idl
  idl/nav_msgs.idl
  idl/sensor_msgs.idl
  idl/diagnostic_msgs.idl
  idl/tf2_msgs.idl
  idl/unitree_api.idl
  idl/unitree_go.idl
  idl/px4_msgs.idl)
idlc_generate(TARGET robostral_dds_idl
  FILES ${ROBOSTRAL_DDS_IDL}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
  DEFAULT_EXTENSIBILITY final
  NO_TYPE_INFO)

# The generated C, compiled once (idlc_generate's interface target would compile it into every
# consumer) and without the project's warning flags, which are not meant for generated code.
add_library(robostral_drivers_dds_messages STATIC)
target_link_libraries(robostral_drivers_dds_messages PRIVATE robostral_dds_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(robostral_drivers_dds_messages SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(robostral_drivers_dds_messages PROPERTIES POSITION_INDEPENDENT_CODE ON)

robostral_library(robostral_drivers_dds
  SOURCES
    cyclone_security.cpp
    cyclone_xml.cpp
    dds_call_counter.cpp
    dds_endpoint.cpp
    dds_io_loop.cpp
    dds_participant.cpp
    dds_qos.cpp
  PUBLIC robostral_core robostral_drivers_dds_messages CycloneDDS::ddsc Threads::Threads)

# The DDS Security plugins: Debian ships them in <libdir>/libddsc0debian, off the library path, an
# upstream install next to libddsc. dds.security.plugin_dir overrides the folder found here.
find_library(ROBOSTRAL_DDS_SECURITY_AUTH_LIBRARY NAMES dds_security_auth PATH_SUFFIXES libddsc0debian)
set(robostral_dds_security_plugin_dir "")
if(ROBOSTRAL_DDS_SECURITY_AUTH_LIBRARY)
  get_filename_component(robostral_dds_security_plugin_dir "${ROBOSTRAL_DDS_SECURITY_AUTH_LIBRARY}" DIRECTORY)
else()
  message(STATUS "Cyclone DDS Security plugins not found: dds.security needs dds.security.plugin_dir")
endif()
target_compile_definitions(robostral_drivers_dds
  PRIVATE ROBOSTRAL_DDS_SECURITY_PLUGIN_DIR="${robostral_dds_security_plugin_dir}")
