# The Python module, imported from build/python/ by Debian's python3 (the one it was built for).
set(gaittrust_python_test_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GAITTRUST_CLI=$<TARGET_FILE:gaittrust>;GAITTRUST_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;GAITTRUST_GAITS=${PROJECT_SOURCE_DIR}/assets/gaits")
add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py)
# gaittrust.optimize against the CLI's files, and client= through pickles in this process.
add_test(NAME python_optimize COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_optimize.py)
# client= on a LocalCluster of 2 worker processes (python3-distributed): about 10 s, most of it
# the cluster's start.
add_test(NAME python_dask COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_dask.py)
set_tests_properties(python_module python_optimize python_dask PROPERTIES TIMEOUT 120
  ENVIRONMENT "${gaittrust_python_test_env}")
gaittrust_label_directory_tests(python)
