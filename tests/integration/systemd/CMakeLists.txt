# integration tests for systemd/
add_test(NAME systemd_unit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit_test.sh ${PROJECT_BINARY_DIR}/systemd/test/robostral-navd.service)
set_tests_properties(systemd_unit PROPERTIES LABELS integration TIMEOUT 60)

# The example configurations: valid for robostral-navd --check-config, every key documented.
add_test(NAME systemd_examples
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.sh $<TARGET_FILE:robostral-navd>
                 ${PROJECT_SOURCE_DIR}/systemd/examples ${PROJECT_SOURCE_DIR}/docs/configuration.md)
set_tests_properties(systemd_examples PROPERTIES LABELS integration TIMEOUT 240)

# `cmake --install` of this build tree into a temporary prefix (needs robostral-navd and
# robostral-nav built, as scripts/test does).
add_test(NAME systemd_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(systemd_install PROPERTIES LABELS integration TIMEOUT 120)

# The Debian packages cpack makes of this build tree (needs everything built, as scripts/test does).
# Not in a sanitized build: packages of sanitized binaries are no product.
if(ROBOSTRAL_SANITIZE STREQUAL "")
  add_test(NAME systemd_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(systemd_package PROPERTIES LABELS integration TIMEOUT 300)
endif()
