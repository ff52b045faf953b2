# gaittrust_kinect: the simulated Kinect, the scene rendered offscreen with VTK (RGB and depth).
# Only the simulation links it; its header is not on gaittrust_render's include path.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources RenderingCore
  RenderingOpenGL2)
add_library(gaittrust_kinect STATIC kinect_renderer.cpp)
target_include_directories(gaittrust_kinect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gaittrust_kinect PUBLIC gaittrust::core PRIVATE ${VTK_LIBRARIES} gaittrust_warnings)
vtk_module_autoinit(TARGETS gaittrust_kinect MODULES ${VTK_LIBRARIES})
