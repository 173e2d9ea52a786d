# Deliberately bad plugins for the tests of the host's rejections: one with
# a wrong ABI version (as badabi.so, and as csv.so in a directory of its own to
# shadow the real one), one without the entry symbol.
set(SPHTUBE_BAD_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad PARENT_SCOPE)
set(SPHTUBE_BAD_CSV_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad-csv PARENT_SCOPE)
function(sphtube_bad_plugin target file name dir)
  add_library(${target} MODULE ${file})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/lib/common)
  target_compile_definitions(${target} PRIVATE BAD_PLUGIN_NAME="${name}")
  target_link_libraries(${target} PRIVATE sphtube_warnings)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${name} C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${dir})
endfunction()
sphtube_bad_plugin(sphtube_test_badabi bad_abi.c badabi ${CMAKE_CURRENT_BINARY_DIR}/bad)
sphtube_bad_plugin(sphtube_test_noentry no_entry.c noentry ${CMAKE_CURRENT_BINARY_DIR}/bad)
sphtube_bad_plugin(sphtube_test_badcsv bad_abi.c csv ${CMAKE_CURRENT_BINARY_DIR}/bad-csv)
