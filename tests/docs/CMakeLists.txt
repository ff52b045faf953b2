# The documentation's code as a reader uses it (issue 20 section 2).
set(GAITTRUST_DOCS_PYTHON ${Python3_EXECUTABLE})
if(NOT GAITTRUST_DOCS_PYTHON)
  set(GAITTRUST_DOCS_PYTHON /usr/bin/python3)
endif()
# Every C++ block in docs/ and README.md compiles against the library's headers.
add_test(NAME docs_cpp_blocks
  COMMAND ${GAITTRUST_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_cpp_blocks.py
          ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} $<TARGET_FILE:gaittrust>
          ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_BINARY_DIR}/core/generated/include
          ${EIGEN3_INCLUDE_DIR})
set_tests_properties(docs_cpp_blocks PROPERTIES TIMEOUT 300)
# README's tour: every shell line in an empty folder with the inputs it names made by the test.
add_test(NAME readme_tour
  COMMAND ${GAITTRUST_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_tour.py
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(readme_tour PROPERTIES TIMEOUT 900)
set_tests_properties(docs_cpp_blocks PROPERTIES LABELS docs)
set_tests_properties(readme_tour PROPERTIES LABELS "docs;slow")
