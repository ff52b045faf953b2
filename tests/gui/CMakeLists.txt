# The GUI tested for real: a GLFW window under xvfb-run, screenshots checked by png_check.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB_TEST REQUIRED IMPORTED_TARGET stb)
add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE PkgConfig::STB_TEST)
# A window manager's close request, for gui_input_test.sh close-request.
find_package(X11 REQUIRED)
add_executable(x_close_request x_close_request.cpp)
target_link_libraries(x_close_request PRIVATE X11::X11)
set(gui_test bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
foreach(preset slither sidewind rolling lateral_undulation linear_progression rolling_helix)
  add_test(NAME gui_screenshot_${preset} COMMAND ${gui_test} screenshot ${preset})
endforeach()
add_test(NAME gui_set_changes_plot_and_3d COMMAND ${gui_test} set-changes-views)
add_test(NAME gui_export_matches_cli COMMAND ${gui_test} export-matches-cli)
add_test(NAME gui_timing_export_matches_cli COMMAND ${gui_test} timing-export-matches-cli)
add_test(NAME gui_timing_panel COMMAND ${gui_test} timing-panel)
add_test(NAME gui_replay_panel COMMAND ${gui_test} replay)
add_test(NAME gui_replay_optimized COMMAND ${gui_test} replay-optimized)
add_test(NAME render_without_display COMMAND ${gui_test} render)
add_test(NAME plot_without_display COMMAND ${gui_test} plot)
add_test(NAME gui_view_overlays COMMAND ${gui_test} view-overlays)
add_test(NAME gui_outputs_checked_first COMMAND ${gui_test} outputs-checked-first)
add_test(NAME gui_hostile_arguments COMMAND ${gui_test} hostile-arguments)
add_test(NAME gui_recorded_overlay COMMAND ${gui_test} recorded-overlay)
add_test(NAME gui_joint_log_overlay COMMAND ${gui_test} joint-log-overlay)
add_test(NAME gui_play_physics COMMAND ${gui_test} play-physics)
add_test(NAME gui_optimize_panel COMMAND ${gui_test} optimize-panel)
set(input_test bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_input_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
foreach(what slider-undo ctrl-s drop menu-export)
  add_test(NAME gui_input_${what} COMMAND ${input_test} ${what})
endforeach()
add_test(NAME gui_input_tooltip_light COMMAND ${input_test} tooltip-light)
add_test(NAME gui_input_plot_zoom COMMAND ${input_test} plot-zoom)
add_test(NAME gui_input_replay_front COMMAND ${input_test} replay-front)
foreach(what discard-quit close-request escape key-taps recover-restore recover-keep
    recover-discard recover-no-file)
  add_test(NAME gui_input_${what} COMMAND ${input_test} ${what})
endforeach()
add_test(NAME gui_input_replay_wheel COMMAND ${input_test} replay-wheel)
add_test(NAME gui_input_layout COMMAND ${input_test} layout)
get_property(gui_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${gui_tests} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RESOURCE_LOCK xvfb LABELS gui)
set_tests_properties(gui_hostile_arguments PROPERTIES TIMEOUT 300)  # some 30 runs, 2 s FIFO waits
# 13 layouts at three scales (the Optimise tab's three among them), each read on two probes once
# settled: 116 s before them, 210 s measured with them while a TSan build ran on both cores.
set_tests_properties(gui_input_layout PROPERTIES TIMEOUT 300)

add_executable(gaittrust_workbench_tests test_workbench.cpp test_replay_model.cpp
  test_timing_panel.cpp test_frame_cost.cpp test_menus.cpp
  test_theme_tooltips.cpp
  test_plot_view.cpp
  test_view_overlays.cpp
  test_replay_view.cpp
  test_recorded_overlay.cpp
  test_session_recovery.cpp
  test_robot_view.cpp
  test_joint_log_overlay.cpp
  test_key_event_queue.cpp
  test_locomotion_readout.cpp
  test_optimize_panel.cpp)
target_link_libraries(gaittrust_workbench_tests PRIVATE gaittrust_gui_lib GTest::gtest_main gaittrust_warnings
  nlohmann_json::nlohmann_json)
target_compile_definitions(gaittrust_workbench_tests PRIVATE GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A stand-in for the XDG desktop portal's file chooser, on a private bus the tests start.
pkg_check_modules(GIO_TEST REQUIRED IMPORTED_TARGET gio-2.0)
add_executable(fake_portal fake_portal.cpp)
target_link_libraries(fake_portal PRIVATE PkgConfig::GIO_TEST gaittrust_warnings)
add_dependencies(gaittrust_workbench_tests fake_portal gaittrust)
target_compile_definitions(gaittrust_workbench_tests PRIVATE GAITTRUST_CLI="$<TARGET_FILE:gaittrust>")
target_compile_definitions(gaittrust_workbench_tests PRIVATE FAKE_PORTAL="$<TARGET_FILE:fake_portal>")
target_link_libraries(gaittrust_workbench_tests PRIVATE PkgConfig::STB_TEST)  # reads exported PNGs
# The replay panel optimises in a background thread, and the Optimise panel searches in one; the
# file chooser has a reader thread.
gaittrust_unity(gaittrust_workbench_tests)
# ... and the Locomotion readout's runs are threads of their own, cancelled by newer edits.
gaittrust_discover_tests(gaittrust_workbench_tests LABEL gui
  THREADS "^(ReplayModel|FileDialog|LocomotionReadout|PlayPhysics|OptimizePanel)[.]")
