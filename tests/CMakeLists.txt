# Tests mirror the source tree: tests/unit/<folder>, tests/integration/<folder>, tests/vm, and
# benchmarks under tests/bench. Each folder's CMakeLists.txt registers its own binaries.
add_subdirectory(support)
foreach(folder core rt drivers controllers planner policy daemon sim)
  add_subdirectory(unit/${folder})
endforeach()
foreach(folder core rt drivers controllers platforms planner policy daemon sim systemd)
  add_subdirectory(integration/${folder})
endforeach()
add_subdirectory(unit/tools)  # Python: tools/rl, tools/vlm, tools/policy
add_subdirectory(integration/tools)  # Python with processes: tools/rl's toy loop
# A sanitized build leaves out the benchmarks (its timings mean nothing) and the qemu test (the guest
# has no sanitizer runtime).
if(ROBOSTRAL_SANITIZE STREQUAL "")
  add_subdirectory(vm)
  add_subdirectory(bench)
endif()

get_property(tsan_tests GLOBAL PROPERTY ROBOSTRAL_TSAN_TESTS)
add_custom_target(robostral_tsan_tests)
if(tsan_tests)
  add_dependencies(robostral_tsan_tests ${tsan_tests})
endif()
