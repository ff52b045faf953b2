# app/ wires the command line (and, later, the GUI) to core/.
add_executable(gaittrust
  main_cli.cpp
  cli/common.cpp
  cli/ascii_plot.cpp
  cli/cmd_presets.cpp
  cli/cmd_curve.cpp
  cli/cmd_trust.cpp
  cli/cmd_sweep.cpp
  cli/cmd_summary.cpp
)
target_include_directories(gaittrust PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaittrust PRIVATE gaittrust::core CLI11::CLI11 gaittrust_warnings)
install(TARGETS gaittrust EXPORT gaittrustTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
