# Debian packages of an install (`scripts/package`, or `cpack` in any build tree):
#   robostral-navd              the daemon, its camera library, the shipped policy model, the unit
#                               with its user, directories and udev rule, the example configurations
#   robostral-navd-torchscript  the diffusion policy's TorchScript backend, the one part that needs
#                               libtorch (policy.kind: diffusion), where built
#   robostral-navd-tools        robostral-nav, the operator's CLI, and robostral-sim where built
# Dependencies come from dpkg-shlibdeps. The maintainer scripts (systemd/debian/) create the user and
# directories and reload systemd and udev; nothing is enabled or started on install.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME robostral-navd)
set(CPACK_PACKAGE_VENDOR Robostral)
set(CPACK_PACKAGE_CONTACT "Robostral runtime team <runtime@robostral.example>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL navd tools)
if(TARGET robostral_torchscript)
  list(APPEND CPACK_COMPONENTS_ALL torchscript)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)

# Descriptions: the first line is the summary; the others at most 79 characters.
set(CPACK_DEBIAN_NAVD_PACKAGE_NAME robostral-navd)
set(CPACK_COMPONENT_NAVD_DESCRIPTION "Robostral Navigate on-robot navigation runtime
robostral-navd follows natural-language instructions with one monocular camera:
a vision-language model's waypoints, a diffusion policy's action chunks and a
100 Hz motion-tracking controller drive wheeled, legged and aerial robots. It
runs as the systemd service robostral-navd; copy an example configuration from
/usr/share/robostral-navd/examples to /etc/robostral-navd/config.yaml first.")
set(CPACK_DEBIAN_NAVD_PACKAGE_RECOMMENDS "systemd, udev")
set(CPACK_DEBIAN_NAVD_PACKAGE_SUGGESTS robostral-navd-torchscript)
set(CPACK_DEBIAN_NAVD_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/systemd/debian/postinst ${PROJECT_SOURCE_DIR}/systemd/debian/prerm
    ${PROJECT_SOURCE_DIR}/systemd/debian/postrm)

set(CPACK_DEBIAN_TORCHSCRIPT_PACKAGE_NAME robostral-navd-torchscript)
set(CPACK_COMPONENT_TORCHSCRIPT_DESCRIPTION "Robostral Navigate diffusion policy on libtorch
The TorchScript backend robostral-navd opens when policy.kind is diffusion: it
runs the shipped or a trained policy network on the CPU through libtorch.")
set(CPACK_COMPONENT_TORCHSCRIPT_DEPENDS navd)

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME robostral-navd-tools)
set(CPACK_COMPONENT_TOOLS_DESCRIPTION "Robostral Navigate operator and simulation tools
robostral-nav instructs, stops and watches a robostral-navd over DDS, replays
its recordings and calibrates its camera; robostral-sim, where built, runs the
simulator's evaluations, data sets, rollouts and soak against robostral-navd.")
set(CPACK_COMPONENT_TOOLS_DEPENDS navd)

include(CPack)

# What the packages hold, to build before cpack when not everything is built (scripts/package).
get_property(plugins GLOBAL PROPERTY ROBOSTRAL_PLUGINS)
add_custom_target(robostral_package_contents)
add_dependencies(robostral_package_contents robostral-navd robostral-nav ${plugins})
if(ROBOSTRAL_SIMULATOR)
  add_dependencies(robostral_package_contents robostral-sim)
endif()

# Each package's /usr/share/doc/<package>/: the copyright and the changelog, compressed, as Debian
# wants them. The changelog's newest entry is this version.
set(changelog ${PROJECT_SOURCE_DIR}/systemd/debian/changelog)
file(STRINGS ${changelog} newest LIMIT_COUNT 1)
if(NOT newest MATCHES "^robostral-navd \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "${changelog}:1: the newest entry is '${newest}', not version ${PROJECT_VERSION} (project())")
endif()
execute_process(COMMAND gzip -9nc ${changelog} OUTPUT_FILE ${PROJECT_BINARY_DIR}/changelog.gz
                COMMAND_ERROR_IS_FATAL ANY)
foreach(component IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER ${component} upper)
  install(FILES ${PROJECT_BINARY_DIR}/changelog.gz ${PROJECT_SOURCE_DIR}/systemd/debian/copyright
          DESTINATION share/doc/${CPACK_DEBIAN_${upper}_PACKAGE_NAME} COMPONENT ${component})
endforeach()
