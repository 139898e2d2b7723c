# Tests that boot a Linux kernel in qemu (label vm).
# SocketCAN against Debian's kernel: scripts/vm-test boots it, tests/vm/socketcan_in_guest.sh runs
# socketcan_vm_test there (vcan0, candump recording). The binary is not a ctest of its own: outside
# the VM its tests skip.
robostral_executable(socketcan_vm_test socketcan_vm_test.cpp)
target_link_libraries(socketcan_vm_test PRIVATE robostral_drivers_can
                      robostral_platforms_odrive_diff GTest::gtest GTest::gtest_main)
add_test(NAME vm.socketcan
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/vm-test --work ${CMAKE_BINARY_DIR}/vm --timeout 540 --
                 sh ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_in_guest.sh $<TARGET_FILE:socketcan_vm_test>
                 $<TARGET_FILE:bench_drivers>)
set_tests_properties(vm.socketcan PROPERTIES LABELS vm TIMEOUT 600)
