# `cmake --install` into a scratch prefix, then a tiny robot-code project does
# find_package(gaittrust), links gaittrust::core, builds and runs.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300)
gaittrust_label_directory_tests(slow)
