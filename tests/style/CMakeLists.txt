# The code's shape, checked on the sources themselves (no build needed): no function in core/,
# render/, app/, ros/ or physics/ longer than 120 lines (issue 21; .clang-tidy's readability-function-size
# says the same, counted from the braces).
add_test(NAME function_size
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_function_size.py --limit 120
    ${PROJECT_SOURCE_DIR})
set_tests_properties(function_size PROPERTIES LABELS unit)
