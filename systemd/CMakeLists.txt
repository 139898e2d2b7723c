# systemd/: the service unit, its user and directories, the JetAuto board's udev rule. `cmake --install`
# puts them in place; they are the robostral-navd package (cmake/RobostralPackaging.cmake).
include(GNUInstallDirs)
set(docdir share/doc/robostral-navd)

# The same unit pointing at the build tree, so the tests can verify it without installing.
file(READ robostral-navd.service.in unit_template)
string(REPLACE "@BINDIR@" "$<TARGET_FILE_DIR:robostral-navd>" unit_for_tests "${unit_template}")
string(REPLACE "@DOCDIR@" "${PROJECT_SOURCE_DIR}" unit_for_tests "${unit_for_tests}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test/robostral-navd.service CONTENT "${unit_for_tests}")

# The installed unit names the binaries where this install puts them (`--prefix`, or /usr in the
# packages), so it is written when installing, from that install's prefix.
install(CODE "
  file(READ \"${CMAKE_CURRENT_SOURCE_DIR}/robostral-navd.service.in\" unit)
  string(REPLACE \"@BINDIR@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\" unit \"\${unit}\")
  string(REPLACE \"@DOCDIR@\" \"\${CMAKE_INSTALL_PREFIX}/${docdir}\" unit \"\${unit}\")
  file(WRITE \"${CMAKE_CURRENT_BINARY_DIR}/installed/robostral-navd.service\" \"\${unit}\")
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE
       FILES \"${CMAKE_CURRENT_BINARY_DIR}/installed/robostral-navd.service\")
" COMPONENT navd)
install(FILES robostral-navd.sysusers DESTINATION lib/sysusers.d RENAME robostral-navd.conf COMPONENT navd)
install(FILES robostral-navd.tmpfiles DESTINATION lib/tmpfiles.d RENAME robostral-navd.conf COMPONENT navd)
install(FILES 60-robostral-rrc.rules DESTINATION lib/udev/rules.d COMPONENT navd)

# One example configuration per platform, under share/ (installing into /etc is left to the
# administrator: `cp` the one that fits to /etc/robostral-navd/config.yaml, README.md), and the
# documents the unit and the examples point to.
install(FILES examples/sim.yaml examples/jetauto.yaml examples/odrive_diff.yaml examples/agilex.yaml
              examples/galaxea_r1.yaml examples/ros2_cmd_vel.yaml examples/unitree_go2.yaml examples/px4.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/robostral-navd/examples COMPONENT navd)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/configuration.md
        DESTINATION ${docdir} COMPONENT navd)
