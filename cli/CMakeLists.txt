add_library(fm_cli_common STATIC cli_common.c cli_paths.c cli_uncertainty.c)
target_link_libraries(fm_cli_common PUBLIC fmatrix PRIVATE fm_warnings)
if(FM_LIBM)
  target_link_libraries(fm_cli_common PUBLIC m)
endif()

# The tools, also for the test wrappers (tests/CMakeLists.txt).
set(FM_CLI_TOOLS fmatrix fmsynth fdiff fmscore)
set(FM_CLI_TOOLS ${FM_CLI_TOOLS} PARENT_SCOPE)
foreach(tool ${FM_CLI_TOOLS})
  add_executable(${tool}_tool ${tool}.c)
  # Relative RPATH: the installed tools find the library wherever the
  # prefix is moved.
  set_target_properties(${tool}_tool PROPERTIES OUTPUT_NAME ${tool}
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  target_link_libraries(${tool}_tool PRIVATE fm_cli_common fmatrix fm_warnings)
  install(TARGETS ${tool}_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# fmatrix --batch estimates pairs on several threads.
target_sources(fmatrix_tool PRIVATE batch.c)
target_link_libraries(fmatrix_tool PRIVATE Threads::Threads)
target_sources(fm_cli_common PRIVATE json_report.c)
target_sources(fmatrix_tool PRIVATE reconstruct.c)
