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

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(spdlog REQUIRED)

option(SPHTUBE_BUILD_TESTS "Build the Catch2 test suite" ON)

add_subdirectory(lib)
add_subdirectory(plugins)
add_subdirectory(cmd)
add_subdirectory(man)

if(SPHTUBE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
