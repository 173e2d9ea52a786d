# Format plugins, one MODULE library per folder, named <format>.so (the
# Debian packaging ships csv.so in sphtube and netcdf.so in sphtube-netcdf).
# A plugin sees only the C header and the header-only sphtube_text: hidden visibility keeps everything but
# the entry symbol private, and --no-undefined makes a plugin that would need
# a symbol from the host fail at link time instead of at dlopen.
function(sphtube_add_format_plugin format)
  set(target sphtube_plugin_${format})
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_link_libraries(${target} PRIVATE sphtube_text sphtube_warnings)
  target_compile_definitions(${target} PRIVATE SPHTUBE_PLUGIN_VERSION="${PROJECT_VERSION}")
  # -fno-gnu-unique: the C++ library's function-local statics would
  # otherwise be exported as unique globals, which no version script hides.
  target_compile_options(${target} PRIVATE -fno-gnu-unique)
  target_link_options(${target} PRIVATE -Wl,--no-undefined
                      -Wl,--version-script=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support/exports.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support/exports.map)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME ${format}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${SPHTUBE_PLUGIN_BUILD_DIR})
  install(TARGETS ${target} LIBRARY DESTINATION ${SPHTUBE_PLUGIN_INSTALL_DIR})
endfunction()

add_subdirectory(csv)
add_subdirectory(netcdf)
