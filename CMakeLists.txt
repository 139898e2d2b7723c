cmake_minimum_required(VERSION 3.25)
project(robostral_navigate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(ROBOSTRAL_WERROR "Treat warnings as errors" ON)
# OFF for a robot's package: robostral-navd then links no simulator code and refuses
# simulation.enabled, and robostral-sim is not installed (docs/simulation.md). The tests need ON.
option(ROBOSTRAL_SIMULATOR "robostral-navd with its simulation mode (simulation.enabled)" ON)
set(ROBOSTRAL_SANITIZE "" CACHE STRING "Sanitizer build: '', 'address' (ASan+UBSan) or 'thread'")
# Sanitized builds default to -O1 with line tables only: the sanitizers' advice, and about half the
# compile time of RelWithDebInfo on CI's two cores.
set(CMAKE_C_FLAGS_SANITIZE "-O1 -g1")
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g1")
if(NOT CMAKE_BUILD_TYPE AND NOT ROBOSTRAL_SANITIZE STREQUAL "")
  set(CMAKE_BUILD_TYPE Sanitize)
elseif(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(cmake/RobostralOptions.cmake)
include(cmake/RobostralDependencies.cmake)
include(cmake/RobostralTesting.cmake)

# Folders in dependency order: arrows only point downwards (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(rt)
add_subdirectory(drivers)
add_subdirectory(controllers)
add_subdirectory(platforms)
add_subdirectory(planner)
add_subdirectory(policy)
add_subdirectory(daemon)
# All of the simulation; the daemon links only sim/robot, and robostral-navd sim/mode through one
# seam (daemon/simulation/simulation_mode.hpp).
add_subdirectory(sim)
add_subdirectory(systemd)
add_subdirectory(models)  # the shipped policy model, installed under share/robostral/
add_subdirectory(tests)
include(cmake/RobostralPackaging.cmake)
