# render/ draws what core/ computes: the plot widget, the snake view, headless figure export.
# It uses ImGui draw lists only (no OpenGL calls), so the same drawing serves the window and the
# software-rasterised figures of `gaittrust render`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(gaittrust_render STATIC
  src/plot_widget.cpp
  src/orbit_camera.cpp
  src/colormap.cpp
  src/pose_graph_view.cpp
  src/snake_view.cpp
  src/deviation_plot.cpp
  src/software_rasterizer.cpp
  src/figure.cpp
  src/opaque_fill.cpp
  src/error_figure.cpp
  src/xy_figure.cpp
  src/locomotion_figure.cpp
  src/ground_grid.cpp
  src/axis_gizmo.cpp
  src/colour_legend.cpp
  src/offscreen_figure.cpp
)
add_library(gaittrust::render ALIAS gaittrust_render)
gaittrust_unity(gaittrust_render)
# Linked into the Python modules (shared objects) with the whole batch, its thread-local plot buffers too.
set_target_properties(gaittrust_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gaittrust_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaittrust_render PUBLIC gaittrust::core PkgConfig::IMGUI PRIVATE PkgConfig::STB gaittrust_warnings)

# The simulated Kinect's VTK renderer is a target and folder of its own (kinect/), so neither this
# library nor the workbench and the command line see VTK.
if(GAITTRUST_BUILD_SIMULATOR)
  add_subdirectory(kinect)
endif()
