# Locomotion physics on MuJoCo (docs/physics.md), a room of its own beside ros/: it includes core,
# never render/, app/ or ros/, and core/ knows nothing of it. Built with MuJoCo when
# GAITTRUST_BUILD_PHYSICS is on and Debian's libmujoco-dev is found; without it the library is the
# body model, the files and a run_locomotion that says the build has no physics.
set(GAITTRUST_PHYSICS_FOUND OFF)
if(GAITTRUST_BUILD_PHYSICS)
  find_package(mujoco QUIET)
  if(mujoco_FOUND)
    set(GAITTRUST_PHYSICS_FOUND ON)
  endif()
endif()
message(STATUS "gaittrust: physics (MuJoCo) ${GAITTRUST_PHYSICS_FOUND}")
set(GAITTRUST_PHYSICS_FOUND ${GAITTRUST_PHYSICS_FOUND} PARENT_SCOPE)

add_library(gaittrust_physics STATIC src/body_model.cpp src/body_points.cpp src/gait_drive.cpp src/link_inertia.cpp src/servo_model.cpp src/locomotion_settings.cpp
  src/locomotion_files.cpp src/locomotion_metrics.cpp)
if(GAITTRUST_PHYSICS_FOUND)
  target_sources(gaittrust_physics PRIVATE src/locomotion.cpp src/anisotropic_friction.cpp)
  target_link_libraries(gaittrust_physics PRIVATE mujoco::mujoco)
else()
  target_sources(gaittrust_physics PRIVATE src/locomotion_none.cpp)
endif()
target_include_directories(gaittrust_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
gaittrust_unity(gaittrust_physics)
# Linked into the Python module too (gaittrust.optimize's physics objectives), a shared object.
set_target_properties(gaittrust_physics PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(gaittrust_physics PUBLIC gaittrust::core
  PRIVATE nlohmann_json::nlohmann_json gaittrust_warnings)
