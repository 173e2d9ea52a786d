cmake_minimum_required(VERSION 3.25)

# One source of truth for the version: the first line of debian/changelog,
# "sphtube (X.Y.Z) ...", which dpkg also reads (tests/man checks that the
# binary, CMake and the changelog agree).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog sphtube_changelog_head LIMIT_COUNT 1)
if(NOT sphtube_changelog_head MATCHES "^sphtube \\(([0-9]+\\.[0-9]+\\.[0-9]+)\\) ")
  message(FATAL_ERROR "debian/changelog: first line '${sphtube_changelog_head}' is not 'sphtube (X.Y.Z) ...'")
endif()
set(sphtube_version ${CMAKE_MATCH_1})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog)

project(sphtube VERSION ${sphtube_version} LANGUAGES C CXX
        DESCRIPTION "One-dimensional SPH shock-tube toolkit")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Numerical code is useless unoptimised; RelWithDebInfo keeps asserts off
  # and symbols on for profiling.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# The build tree mirrors the install layout (docs/INTERFACES.md, Plugins) so the
# binary finds its plugins by the same relative path in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(SPHTUBE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/sphtube/plugins)
set(SPHTUBE_PLUGIN_BUILD_DIR ${PROJECT_BINARY_DIR}/${SPHTUBE_PLUGIN_INSTALL_DIR})

# The project's warnings, for its own targets: each links sphtube_warnings
# PRIVATE, so nothing that consumes a target inherits them.
add_library(sphtube_warnings INTERFACE)
target_compile_options(sphtube_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

# The flags of the files whose loops are vectorised, and of the tests that
# check them to the bit (lib/CMakeLists.txt says why each is there).
set(SPHTUBE_VECTOR_FLAGS -fno-trapping-math -ffp-contract=off)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(spdlog REQUIRED)

option(SPHTUBE_BUILD_TESTS "Build the Catch2 test suite" ON)
# Each in a build directory of its own: scripts/sanitize.sh (the test suite
# under ASan and UBSan) and scripts/fuzz.sh (the libFuzzer targets of
# tests/fuzz, which need clang).
option(SPHTUBE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPHTUBE_FUZZ "Build the tests/fuzz targets with libFuzzer (clang; implies SPHTUBE_SANITIZE)" OFF)
if(SPHTUBE_SANITIZE OR SPHTUBE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPHTUBE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPHTUBE_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Coverage for the fuzzer in everything it reaches, the plugins included.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(lib)
add_subdirectory(plugins)
add_subdirectory(cmd)
add_subdirectory(man)

if(SPHTUBE_FUZZ)
  # The fuzz targets read and parse, and never run a scheme, which clang 14
  # cannot compile (a lambda capturing a structured binding is C++20 that
  # clang has from version 16): the fuzz build's library leaves the schemes
  # out. The step's blocks (src/scheme/step_blocks.cpp) stay in, and must
  # build with clang 14, which they do: they include no scheme header. The plugins' -fno-gnu-unique is GCC's alone, and a plugin built
  # with clang's sanitizers leaves their runtime's symbols to the fuzzer
  # binary that dlopens it, which --no-undefined refuses.
  get_target_property(sphtube_core_sources sphtube_core SOURCES)
  list(FILTER sphtube_core_sources EXCLUDE REGEX "/scheme_[A-Za-z0-9]+\\.cpp$")
  set_target_properties(sphtube_core PROPERTIES SOURCES "${sphtube_core_sources}")
  foreach(plugin sphtube_plugin_csv sphtube_plugin_netcdf)
    get_target_property(options ${plugin} COMPILE_OPTIONS)
    list(REMOVE_ITEM options -fno-gnu-unique)
    set_target_properties(${plugin} PROPERTIES COMPILE_OPTIONS "${options}")
    get_target_property(options ${plugin} LINK_OPTIONS)
    list(REMOVE_ITEM options -Wl,--no-undefined)
    set_target_properties(${plugin} PROPERTIES LINK_OPTIONS "${options}")
  endforeach()
endif()

if(SPHTUBE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
