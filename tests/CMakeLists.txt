find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_subdirectory(plugins)

add_executable(sphtube_tests
  main.cpp
  unit/test_kernel.cpp
  unit/test_riemann.cpp
  unit/test_neighbours.cpp
  unit/test_scene_init.cpp
  unit/test_plugin_host.cpp
  unit/test_text.cpp
  unit/test_terms.cpp
  unit/test_banded.cpp
  unit/test_step_blocks.cpp
  unit/test_force_pass.cpp
  unit/test_threads.cpp
  unit/test_contact_metrics.cpp
  regression/test_conservation.cpp
  regression/test_sod.cpp
  regression/test_scenes.cpp
  regression/test_driver.cpp
  regression/test_gsph.cpp
  regression/test_pressure_energy.cpp
  regression/test_reconstructed.cpp
  cli/test_cli.cpp
  cli/test_formats.cpp
  cli/test_plot_data.cpp
  cli/test_safe_io.cpp
  cli/test_restart.cpp
  cli/test_habits.cpp
  cli/test_sweep.cpp
)
target_link_libraries(sphtube_tests PRIVATE sphtube_core sphtube_warnings Catch2::Catch2 spdlog::spdlog)
# The unit tests of the scheme's internals (the thread pool) include lib/src.
target_include_directories(sphtube_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(sphtube_tests PRIVATE
  SPHTUBE_BINARY="$<TARGET_FILE:sphtube>"
  SPHTUBE_VERSION="${PROJECT_VERSION}"
  SPHTUBE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SPHTUBE_PLUGIN_BUILD_DIR="${SPHTUBE_PLUGIN_BUILD_DIR}"
  SPHTUBE_BAD_PLUGIN_DIR="${SPHTUBE_BAD_PLUGIN_DIR}"
  SPHTUBE_BAD_CSV_DIR="${SPHTUBE_BAD_CSV_DIR}"
  SPHTUBE_BUILD_DIR="${PROJECT_BINARY_DIR}"
  SPHTUBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sphtube_tests sphtube sphtube_plugin_netcdf
  sphtube_test_badabi sphtube_test_noentry sphtube_test_badcsv)
# As the schemes are (lib/CMakeLists.txt), so that the banded sums tested
# are the vectorised ones and the scalar references compile alike.
set_source_files_properties(unit/test_banded.cpp unit/test_step_blocks.cpp unit/test_force_pass.cpp PROPERTIES COMPILE_OPTIONS
                            "${SPHTUBE_VECTOR_FLAGS};-fno-math-errno")
catch_discover_tests(sphtube_tests)

# The manual pages against the binary they document, and the version that
# debian/changelog, CMake and `sphtube --version` must agree on.
set(check_man ${CMAKE_CURRENT_SOURCE_DIR}/man/check_man.sh)
set(man_source ${PROJECT_SOURCE_DIR}/man)
foreach(check IN ITEMS pages options synopsis scene-keys scenes choices examples)
  add_test(NAME man_${check} COMMAND bash ${check_man} ${check} $<TARGET_FILE:sphtube> ${man_source})
endforeach()
add_test(NAME man_lint COMMAND bash ${check_man} lint ${man_source})
add_test(NAME version_agrees
         COMMAND bash ${check_man} version $<TARGET_FILE:sphtube> ${PROJECT_SOURCE_DIR}/debian/changelog
                 ${PROJECT_VERSION})
set_tests_properties(man_pages man_options man_synopsis man_scene-keys man_scenes man_choices man_examples man_lint
                     version_agrees
                     PROPERTIES LABELS "cli;man")

# The repository is self-contained: comments and documents cite docs/ and
# published sources, never a file outside the repository (issue 8).
add_test(NAME docs_self_contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_self_contained PROPERTIES LABELS "docs")

# The bash completion sourced in bash, completing lines against the binary.
add_test(NAME completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion/check_completion.sh $<TARGET_FILE:sphtube>
                 ${PROJECT_SOURCE_DIR}/cmd/sphtube.bash-completion)
set_tests_properties(completion PROPERTIES LABELS "cli")

# The example scene files that the package installs run as their comments say.
add_test(NAME docs_examples
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_examples.sh $<TARGET_FILE:sphtube>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(docs_examples PROPERTIES LABELS "docs")

# The numbers the manual pages quote are the ones the binary measures now.
add_test(NAME man_numbers
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/man-numbers.sh --check $<TARGET_FILE:sphtube>)
set_tests_properties(man_numbers PROPERTIES LABELS "cli;man")

# What a Python user does with the outputs (xarray, pandas): Debian's
# python3, since another python3 on PATH may lack the packages. Where they
# are missing (a clean package build) the test is left out, and says so.
find_program(SPHTUBE_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SPHTUBE_DEBIAN_PYTHON)
  execute_process(COMMAND ${SPHTUBE_DEBIAN_PYTHON} -c "import xarray, netCDF4, pandas, matplotlib"
                  RESULT_VARIABLE python_packages_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(SPHTUBE_DEBIAN_PYTHON AND python_packages_missing EQUAL 0)
  add_test(NAME python_xarray
           COMMAND ${SPHTUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_xarray.py $<TARGET_FILE:sphtube>
                   ${PROJECT_SOURCE_DIR}/docs/PYTHON.md)
else()
  message(STATUS "no /usr/bin/python3 with xarray, netCDF4, pandas and matplotlib: the python_xarray test is "
                 "left out (apt-get install python3-xarray python3-netcdf4 python3-pandas python3-matplotlib)")
endif()
# The fuzz targets, replayed over their corpora (libFuzzer only with SPHTUBE_FUZZ).
add_subdirectory(fuzz)
