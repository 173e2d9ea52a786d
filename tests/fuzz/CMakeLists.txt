# The fuzz targets (docs/CODING.md, Tests): each is a libFuzzer entry
# point, LLVMFuzzerTestOneInput, with its seed corpus in the folder of its
# name. Built with SPHTUBE_FUZZ (clang, scripts/fuzz.sh) they link libFuzzer;
# in every other build replay_main.cpp runs them once over their corpus, and
# ctest does so, so that an input that once crashed a target stays a test.
set(fuzz_targets csv_reader netcdf_reader scene_parser riemann_args)
foreach(name IN LISTS fuzz_targets)
  set(target fuzz_${name})
  add_executable(${target} ${name}.cpp)
  target_link_libraries(${target} PRIVATE sphtube_core sphtube_warnings)
  if(SPHTUBE_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME ${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name})
    set_tests_properties(${target} PROPERTIES LABELS "fuzz")
  endif()
endforeach()
# The readers dlopen the plugins they read through.
add_dependencies(fuzz_csv_reader sphtube_plugin_csv)
add_dependencies(fuzz_netcdf_reader sphtube_plugin_netcdf sphtube_plugin_csv)
# netcdf_reader edits its files through the netCDF library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
target_link_libraries(fuzz_netcdf_reader PRIVATE PkgConfig::NETCDF)
target_compile_definitions(fuzz_netcdf_reader PRIVATE SPHTUBE_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}")
# riemann's arguments go through the command itself.
target_sources(fuzz_riemann_args PRIVATE ${PROJECT_SOURCE_DIR}/cmd/riemann.cpp ${PROJECT_SOURCE_DIR}/cmd/common.cpp)
target_link_libraries(fuzz_riemann_args PRIVATE Boost::program_options spdlog::spdlog)
