add_executable(sphtube
  sphtube.cpp
  checked_stdout.cpp
  common.cpp
  init.cpp
  run.cpp
  riemann.cpp
  compare.cpp
  convert.cpp
  plugins.cpp
  plot_data.cpp
  sweep.cpp
  help.cpp
)
# Boost.Program_options parses the command line, here only: the library reads
# scene files with its own INI reader (lib/include/sphtube/ini.hpp).
target_link_libraries(sphtube PRIVATE sphtube_core sphtube_warnings Boost::program_options spdlog::spdlog)
# `sphtube help` finds the pages by this path from the binary's directory:
# the same in the build tree (man/CMakeLists.txt mirrors the layout) and
# when installed.
file(RELATIVE_PATH sphtube_mandir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_MANDIR})
target_compile_definitions(sphtube PRIVATE SPHTUBE_MANDIR_FROM_BINDIR="${sphtube_mandir_from_bindir}")
install(TARGETS sphtube RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The binary cannot read or write a snapshot without the CSV plugin.
add_dependencies(sphtube sphtube_plugin_csv)
# bash completion, where bash-completion looks for it by the command's name.
install(FILES sphtube.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME sphtube)
