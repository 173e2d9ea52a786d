# The SPH library: static, linked into the one binary (docs/INTERFACES.md,
# Debian packaging: plugins only see the C ABI).
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

# The reference solutions of blast-wave and shu-osher (made by
# scripts/make-reference.sh) are built into the library rather than installed
# and searched for: a few hundred kB, and compare works the same from the
# build tree, an install or a copied binary. CMake re-runs when a file changes.
foreach(scene blast-wave shu-osher)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/data/${scene}-reference.csv)
  string(TOUPPER ${scene} var)
  string(REPLACE "-" "_" var ${var})
  if(EXISTS ${file})
    file(READ ${file} SPHTUBE_REFERENCE_${var})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  else()
    set(SPHTUBE_REFERENCE_${var} "")
    message(STATUS "no ${file}: compare has no reference for ${scene}")
  endif()
endforeach()
configure_file(src/reference_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/reference_data.cpp @ONLY)

# lib/common: the plugin ABI header (format_plugin.h), the header-only text
# helpers (text.hpp, numbers.hpp) and the temporary output file
# (temp_file.hpp), all that the format plugins see of the project: they
# share these with the core while linking nothing of it, and cannot include
# the core's own headers (lib/include).
add_library(sphtube_text INTERFACE)
target_include_directories(sphtube_text INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common>)

# One translation unit per kernel for the schemes (their force passes are
# the slowest code to compile), so that a build compiles them in parallel.
set(sphtube_scheme_sources)
foreach(kernel KernelM4 KernelM5 KernelM6 KernelWendlandC2 KernelWendlandC4 KernelWendlandC6)
  set(SCHEME_KERNEL ${kernel})
  configure_file(src/scheme/scheme_kernel.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/scheme_${kernel}.cpp @ONLY)
  list(APPEND sphtube_scheme_sources ${CMAKE_CURRENT_BINARY_DIR}/scheme_${kernel}.cpp)
endforeach()
# Variable-location tracking for the debugger is a fifth of these files'
# compile time (measured on the M4 file at -O2 -g: 76 s with it, 62 s
# without); it does not change the code, and line tables and symbols for
# profiling stay. -fno-trapping-math: GCC may then evaluate both sides of a
# kernel's `q < 1` branch in a loop and select, which is what lets it
# vectorise the banded density sums (summation_density.hpp); the project
# never unmasks a floating-point trap, and IEEE results do not change.
# -ffp-contract=off: those sums have an x86-64-v3 clone, and with it GCC
# would fuse multiplies and adds there and nowhere else, so that the bits
# would depend on the processor. (Both are SPHTUBE_VECTOR_FLAGS.)
# -fno-math-errno: without it GCC makes sqrt a test and a conditional call
# (to set errno for a negative argument, which nothing here reads) that
# keeps a loop scalar; the root itself is the same correctly rounded one.
set_source_files_properties(${sphtube_scheme_sources} PROPERTIES COMPILE_OPTIONS
                            "-fno-var-tracking-assignments;${SPHTUBE_VECTOR_FLAGS};-fno-math-errno")
# The step's vectorised blocks likewise.
set_source_files_properties(src/scheme/step_blocks.cpp PROPERTIES COMPILE_OPTIONS
                            "${SPHTUBE_VECTOR_FLAGS};-fno-math-errno")

# The built-in scenes, for the same reason: scenes/index names them in
# `init --list` order with their summaries, and each is the text of
# scenes/NAME.ini. CMake re-runs when the index or a scene changes.
set(scene_dir ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene_dir}/index)
file(STRINGS ${scene_dir}/index scene_lines REGEX "^[^#]")
set(SPHTUBE_BUILTIN_SCENES "")
foreach(line IN LISTS scene_lines)
  if(NOT line MATCHES "^([a-z0-9-]+) ([^\\\"]+)$")
    message(FATAL_ERROR "${scene_dir}/index: expected 'NAME SUMMARY' (no \\ or \"), got '${line}'")
  endif()
  set(name ${CMAKE_MATCH_1})
  set(summary ${CMAKE_MATCH_2})
  set(file ${scene_dir}/${name}.ini)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${scene_dir}/index names ${name}, but there is no ${file}")
  endif()
  file(READ ${file} text)
  string(FIND "${text}" ")sphtube_ini\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${file} holds ')sphtube_ini\"', which ends the string it is built into")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  string(APPEND SPHTUBE_BUILTIN_SCENES
         "      {\"${name}\", \"${summary}\",\n       R\"sphtube_ini(${text})sphtube_ini\"},\n")
endforeach()
configure_file(src/builtin_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp @ONLY)

add_library(sphtube_core STATIC
  ${sphtube_scheme_sources}
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/reference_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes.cpp
  src/riemann.cpp
  src/ini.cpp
  src/scene.cpp
  src/scene_keys.cpp
  src/snapshot.cpp
  src/plugin_host.cpp
  src/kernel.cpp
  src/neighbours.cpp
  src/boundaries/registry.cpp
  src/boundaries/wall.cpp
  src/boundaries/frozen.cpp
  src/boundaries/periodic.cpp
  src/boundaries/open.cpp
  src/init.cpp
  src/simulation.cpp
  src/driver.cpp
  src/scheme/thread_pool.cpp
  src/scheme/thread_choice.cpp
  src/scheme/step_blocks.cpp
  src/compare.cpp
  src/contact_metrics.cpp
  src/sweep.cpp
  src/plot.cpp
)
target_include_directories(sphtube_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(sphtube_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The run's own thread pool (src/scheme/thread_pool.cpp) for `run --threads`.
find_package(Threads REQUIRED)
# No public header needs spdlog: the commands and tests that log link
# spdlog themselves.
target_link_libraries(sphtube_core PUBLIC sphtube_text)
target_link_libraries(sphtube_core PRIVATE sphtube_warnings spdlog::spdlog Threads::Threads)
set_target_properties(sphtube_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(sphtube_core PRIVATE ${CMAKE_DL_LIBS})
# The plugin directory relative to the binary's, the same in the build tree
# (which mirrors the install layout) and under CMAKE_INSTALL_PREFIX.
file(RELATIVE_PATH sphtube_plugin_relative_dir
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${SPHTUBE_PLUGIN_INSTALL_DIR})
target_compile_definitions(sphtube_core PRIVATE SPHTUBE_PLUGIN_RELATIVE_DIR="${sphtube_plugin_relative_dir}")
