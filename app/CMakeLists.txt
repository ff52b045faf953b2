# app/ wires the command line (and, later, the GUI) to core/.
# Option checks, output and progress conventions shared by both programs.
add_library(gaittrust_app_common STATIC cli/common.cpp cli/rule_options.cpp)
target_include_directories(gaittrust_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaittrust_app_common PUBLIC gaittrust::core CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE gaittrust_warnings)

add_executable(gaittrust
  main_cli.cpp
  cli/ascii_plot.cpp
  cli/cmd_presets.cpp
  cli/cmd_curve.cpp
  cli/joint_log_arguments.cpp
  cli/cmd_gait_fit.cpp
  cli/curve_source.cpp
  cli/cmd_trust.cpp
  cli/cmd_timing.cpp
  cli/cmd_sweep.cpp
  cli/cmd_summary.cpp
  cli/cmd_render.cpp
  cli/cmd_plot.cpp
  cli/cmd_ate.cpp
  cli/cmd_rpe.cpp
  cli/cmd_ape.cpp
  cli/evo_forms.cpp
  cli/cmd_graph.cpp
  cli/cmd_replay.cpp
  cli/cmd_robot.cpp
  cli/bag_options.cpp
)
target_include_directories(gaittrust PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gaittrust_unity(gaittrust)
target_link_libraries(gaittrust PRIVATE gaittrust_app_common gaittrust::render nlohmann_json::nlohmann_json gaittrust_warnings)
# rosbag input (replay, ate, rpe --bag): rosbag_storage behind it when found (ros/).
target_link_libraries(gaittrust PRIVATE gaittrust_bag)
install(TARGETS gaittrust EXPORT gaittrustTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# locomote and servo fit: a program of their own (run by the front from its folder) with MuJoCo
# physics behind it when found (physics/), so the other commands map no libmujoco.
add_executable(gaittrust-physics main_physics.cpp cli/cmd_locomote.cpp cli/cmd_servo.cpp
  cli/locomotion_options.cpp)
gaittrust_unity(gaittrust-physics)
target_include_directories(gaittrust-physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaittrust-physics PRIVATE gaittrust_app_common gaittrust_physics gaittrust::render
  nlohmann_json::nlohmann_json gaittrust_warnings)
install(TARGETS gaittrust-physics RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# optimize: a program of its own too, since pagmo links Boost (the front maps none at start).
find_package(Pagmo REQUIRED)
add_library(gaittrust_optimize STATIC optimize/trust_objectives.cpp optimize/motion_objectives.cpp
  optimize/pareto_search.cpp optimize/local_batch.cpp optimize/pareto_figure.cpp)
target_include_directories(gaittrust_optimize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
gaittrust_unity(gaittrust_optimize)
# Linked into the Python module (gaittrust.optimize) too, a shared object.
set_target_properties(gaittrust_optimize PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(gaittrust_optimize PUBLIC gaittrust::core gaittrust_physics gaittrust::render
  PRIVATE Pagmo::pagmo
  gaittrust_warnings)
add_executable(gaittrust-optimize main_optimize.cpp cli/cmd_optimize.cpp)
target_link_libraries(gaittrust-optimize PRIVATE gaittrust_app_common gaittrust_optimize
  nlohmann_json::nlohmann_json gaittrust_warnings)
install(TARGETS gaittrust-optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every `gaittrust` in the build tree has its physics and optimiser commands beside it.
add_dependencies(gaittrust gaittrust-physics gaittrust-optimize)

# The workbench GUI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED)
add_library(gaittrust_gui_lib STATIC
  gui/document.cpp
  gui/workbench.cpp
  gui/panels/file_panel.cpp
  gui/panels/gait_editor_panel.cpp
  gui/panels/snake_view_panel.cpp
  gui/panels/deviation_panel.cpp
  gui/panels/trust_panel.cpp
  gui/panels/timing_panel.cpp
  gui/timing_model.cpp
  gui/panels/status_bar.cpp
  gui/panels/unsaved_dialog.cpp
  gui/shortcuts.cpp
  gui/parameter_widgets.cpp
  gui/panels/replay_panel.cpp
  gui/replay_model.cpp
  gui/session.cpp
  gui/scripted_run.cpp
  gui/panel_cover.cpp
  gui/panels/menu_bar.cpp
  gui/panels/help_windows.cpp
  gui/file_dialog.cpp
  gui/portal_chooser.cpp
  gui/dropped_file.cpp
  gui/joint_log_readout.cpp
  gui/locomotion_readout.cpp
  gui/panels/locomotion_panel.cpp
  gui/ui_theme.cpp
  gui/probe.cpp
  gui/item_tooltip.cpp
  gui/key_event_queue.cpp
  gui/key_event_log.cpp
  gui/platform/glfw_key_codes.cpp
  gui/row_layout.cpp
  gui/optimize_model.cpp
  gui/panels/optimize_panel.cpp
)
target_include_directories(gaittrust_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
gaittrust_unity(gaittrust_gui_lib)
# The shortcuts' key codes are GLFW's constants (its header only: the library links no window).
target_include_directories(gaittrust_gui_lib PRIVATE ${GLFW_INCLUDE_DIRS})
# The Optimise panel runs `optimize`'s search (library gaittrust_optimize, pagmo2).
target_link_libraries(gaittrust_gui_lib PUBLIC gaittrust_app_common gaittrust::render
  gaittrust_optimize PRIVATE nlohmann_json::nlohmann_json gaittrust_warnings)
# The Locomotion readout runs the physics library only where it is built with MuJoCo; else the
# readout says "physics not built" (gui/locomotion_simulation_none.cpp).
if(GAITTRUST_PHYSICS_FOUND)
  target_sources(gaittrust_gui_lib PRIVATE gui/locomotion_simulation.cpp)
  target_link_libraries(gaittrust_gui_lib PRIVATE gaittrust_physics)
else()
  target_sources(gaittrust_gui_lib PRIVATE gui/locomotion_simulation_none.cpp)
endif()
# The XDG desktop portal's file chooser is asked over D-Bus with GIO (app layer only; whether a
# portal runs is found out at run time).
pkg_check_modules(GIO REQUIRED IMPORTED_TARGET gio-2.0)
target_link_libraries(gaittrust_gui_lib PRIVATE PkgConfig::GIO)
# The window (gui/platform/: GLFW, OpenGL and ImGui's backends) and the frame loop.
add_executable(gaittrust-gui main_gui.cpp gui/platform/glfw_window.cpp gui/platform/screenshot.cpp
  gui/platform/gl_clear_fill.cpp)
target_link_libraries(gaittrust-gui PRIVATE gaittrust_gui_lib PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS} gaittrust_warnings)
install(TARGETS gaittrust-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The Python module (app/python/).
if(GAITTRUST_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GAITTRUST_BUILD_SIMULATOR)
# The simulated Kinect experiment: a library (app/sim/: noise model, point map, frame schedule,
# the run itself; VTK rendering, OpenCV odometry) tested by tests/sim/, and a program of its own,
# run by `gaittrust simulate`, so the other commands start without loading VTK and OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(gaittrust_sim STATIC sim/simulation.cpp sim/point_map.cpp sim/kinect_noise.cpp
  sim/frame_schedule.cpp sim/sampled_camera_path.cpp)
target_include_directories(gaittrust_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(gaittrust_sim PUBLIC gaittrust::core
  PRIVATE gaittrust_kinect gaittrust_vision ${OpenCV_LIBS} gaittrust_warnings)
# --motion physics: locomote's option parsing and the physics library (MuJoCo when found).
add_executable(gaittrust-simulate main_simulate.cpp cli/locomotion_options.cpp)
target_link_libraries(gaittrust-simulate PRIVATE gaittrust_sim gaittrust_app_common gaittrust_physics
  gaittrust_warnings)
install(TARGETS gaittrust-simulate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
