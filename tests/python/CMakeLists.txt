# The Python module, imported from build/python/ by Debian's python3 (the one it was built for).
add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py)
set_tests_properties(python_module PROPERTIES TIMEOUT 120 ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GAITTRUST_CLI=$<TARGET_FILE:gaittrust>;GAITTRUST_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;GAITTRUST_GAITS=${PROJECT_SOURCE_DIR}/assets/gaits")
gaittrust_label_directory_tests(python)
