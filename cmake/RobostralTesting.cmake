# robostral_test(NAME name SOURCES ... LIBS ... LABEL unit|integration|vm [TIMEOUT s] [TSAN] [REALTIME]
#                [FIXTURES f])
# One gtest executable registered with ctest under a label; `scripts/test` runs every label.
# TSAN marks a test that exercises threads (or starts the threaded daemon): it also gets the label
# `tsan`, and the target robostral_tsan_tests builds all of them (scripts/test runs them in a
# ThreadSanitizer build). Every test runs under ASan+UBSan; under TSan a test without threads can show
# no race, and the simulation's compute-bound tests run 40-70 times slower there.
# REALTIME marks a test whose daemon must keep its 100 Hz deadlines: it runs alone (RUN_SERIAL), since
# under `ctest -j` on two cores a sanitized daemon beside another test misses deadlines until it faults
# (missed_deadlines), which is the safety supervisor working, not a defect of the code under test.
enable_testing()
include(GoogleTest)

# What every test's compile shares. Tests build at -O1 with line tables in a release build; the code
# under test keeps the build's own flags, and a sanitized build is -O1 -g1 throughout. At
# RelWithDebInfo's -O2 -g a test took twice as long to compile, and tests are half the tree. One
# precompiled header of gtest, Eigen, nlohmann::json, OpenCV's core and the standard library is built
# once and reused by every test: parsing those was a third of a test's compile. GCC takes a
# precompiled header only from a compile with the same flags, so every test gets them from here.
function(robostral_test_compile_settings target)
  target_link_libraries(${target} PRIVATE robostral_options GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(${target} SYSTEM PRIVATE
                             $<TARGET_PROPERTY:OpenCV::core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(${target} PRIVATE ROBOSTRAL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  # At -O1 GCC 12 guesses wrong about std::optional (-Wmaybe-uninitialized, which its manual says
  # depends on the optimisation, as in the sanitized build); the code under test keeps the warning.
  target_compile_options(${target} PRIVATE "$<$<CONFIG:RelWithDebInfo,Release>:-O1;-g1>"
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()
file(WRITE ${CMAKE_BINARY_DIR}/robostral_test_pch.cpp "// The translation unit robostral_test_pch's header is built with.\n")
add_library(robostral_test_pch OBJECT ${CMAKE_BINARY_DIR}/robostral_test_pch.cpp)
robostral_test_compile_settings(robostral_test_pch)
target_precompile_headers(robostral_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <opencv2/core.hpp>
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdlib> <cstring> <filesystem>
  <fstream> <functional> <map> <memory> <optional> <sstream> <string> <thread> <vector>)
function(robostral_test)
  cmake_parse_arguments(ARG "TSAN;REALTIME" "NAME;LABEL;TIMEOUT;FIXTURES" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL MATCHES "^(unit|integration|vm)$")
    message(FATAL_ERROR "robostral_test(${ARG_NAME}): LABEL must be unit, integration or vm")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set(labels ${ARG_LABEL})
  if(ARG_TSAN)
    set_property(GLOBAL APPEND PROPERTY ROBOSTRAL_TSAN_TESTS ${ARG_NAME})
  endif()
  robostral_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  robostral_test_compile_settings(${ARG_NAME})
  target_precompile_headers(${ARG_NAME} REUSE_FROM robostral_test_pch)
  set(properties LABELS "${labels}" TIMEOUT ${ARG_TIMEOUT})
  if(ARG_FIXTURES)
    list(APPEND properties FIXTURES_REQUIRED ${ARG_FIXTURES})
  endif()
  if(ARG_REALTIME)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${ARG_NAME} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
  if(ARG_TSAN)
    # gtest_discover_tests flattens a list value: set both labels after discovery instead.
    set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_labels.cmake")
    file(WRITE "${label_script}"
         "foreach(test IN LISTS ${ARG_NAME}_TESTS)\n"
         "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${ARG_LABEL};tsan\")\n"
         "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
  endif()
endfunction()

# robostral_benchmark(NAME name SOURCES ... LIBS ...): a Google Benchmark binary, never a ctest.
function(robostral_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  robostral_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} benchmark::benchmark)
endfunction()
