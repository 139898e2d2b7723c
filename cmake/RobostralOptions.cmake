# Compiler warnings and sanitizers, applied through the interface target robostral_options that every
# project target links.
add_library(robostral_options INTERFACE)
target_compile_options(robostral_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(ROBOSTRAL_WERROR)
  target_compile_options(robostral_options INTERFACE -Werror)
endif()

# GCC's -Wmaybe-uninitialized gives false positives on instrumented code (std::regex, std::function):
# its manual says so; the unsanitized build keeps the warning.
if(NOT ROBOSTRAL_SANITIZE STREQUAL "" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(robostral_options INTERFACE -Wno-maybe-uninitialized)
endif()
if(ROBOSTRAL_SANITIZE STREQUAL "address")
  target_compile_options(robostral_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(robostral_options INTERFACE -fsanitize=address,undefined)
elseif(ROBOSTRAL_SANITIZE STREQUAL "thread")
  target_compile_options(robostral_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(robostral_options INTERFACE -fsanitize=thread)
  # The suppressions reach every executable (tests and the daemons the tests start) as an object file:
  # from a static library the linker would not pull a symbol only the TSan runtime asks for.
  add_library(robostral_sanitizer_support OBJECT ${CMAKE_CURRENT_LIST_DIR}/tsan_suppressions.cpp)
elseif(NOT ROBOSTRAL_SANITIZE STREQUAL "")
  message(FATAL_ERROR "ROBOSTRAL_SANITIZE must be '', 'address' or 'thread', not '${ROBOSTRAL_SANITIZE}'")
endif()

# robostral_executable(name sources...): a program of the project, with the warnings and, in a
# thread-sanitized build, the suppressions.
function(robostral_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE robostral_options)
  if(TARGET robostral_sanitizer_support)
    target_link_libraries(${name} PRIVATE robostral_sanitizer_support)
  endif()
endfunction()

# Third-party headers are included as system headers so their warnings do not break -Werror.
function(robostral_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE robostral_options ${ARG_PRIVATE})
endfunction()

# robostral_plugin(name entry.cpp library [COMPONENT package]): lib<name>.so, a library the daemon
# opens at run time (core/plugin_library.hpp). It exports only its entry point; the static `library`
# it wraps (built position-independent) and the copy of core that comes with it stay its own.
# Installed to lib/robostral/, where the installed daemon looks first, in the install component (the
# Debian package, cmake/RobostralPackaging.cmake) named, by default navd.
function(robostral_plugin name entry library)
  cmake_parse_arguments(ARG "" "COMPONENT" "" ${ARGN})
  if(NOT ARG_COMPONENT)
    set(ARG_COMPONENT navd)
  endif()
  add_library(${name} MODULE ${entry})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE robostral_options ${library})
  target_compile_options(${name} PRIVATE -fvisibility=hidden)
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL)
  install(TARGETS ${name} LIBRARY DESTINATION lib/robostral COMPONENT ${ARG_COMPONENT})
  set_property(GLOBAL APPEND PROPERTY ROBOSTRAL_PLUGINS ${name})
endfunction()
