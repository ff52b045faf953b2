# The Python module `gaittrust` (pybind11): built into build/python/, installed under the Python
# site directory. Debian's /usr/bin/python3 by default, whose numpy is python3-numpy.
# (Python3 is found in the top-level CMakeLists.txt, so the tests use the same interpreter.)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation, which only slows the build of these thin wrappers.
pybind11_add_module(gaittrust_python NO_EXTRAS module.cpp gait_bindings.cpp curve_bindings.cpp
  trust_bindings.cpp metrics_bindings.cpp sweep_bindings.cpp robot_bindings.cpp
  joint_log_bindings.cpp robot_handle.cpp client_batches.cpp)
set_target_properties(gaittrust_python PROPERTIES OUTPUT_NAME gaittrust
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
gaittrust_unity(gaittrust_python)
target_link_libraries(gaittrust_python PRIVATE gaittrust::core gaittrust_warnings)
# gaittrust.optimize: app/optimize's search in a module of its own, `_gaittrust_optimize`, which
# gaittrust imports on first use: pagmo2 (Boost, TBB) takes about 0.25 s to load.
pybind11_add_module(gaittrust_optimize_python NO_EXTRAS optimize_module.cpp optimize_bindings.cpp
  robot_handle.cpp client_batches.cpp)
set_target_properties(gaittrust_optimize_python PROPERTIES OUTPUT_NAME _gaittrust_optimize
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
gaittrust_unity(gaittrust_optimize_python)
target_link_libraries(gaittrust_optimize_python PRIVATE gaittrust::core gaittrust_optimize
  gaittrust_warnings)
# Built with the module, so build/python always has both.
add_dependencies(gaittrust_python gaittrust_optimize_python)
# /usr/local/lib/python3.X/dist-packages is on Debian's sys.path for the default prefix.
set(GAITTRUST_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS gaittrust_python gaittrust_optimize_python
  LIBRARY DESTINATION ${GAITTRUST_PYTHON_INSTALL_DIR})
