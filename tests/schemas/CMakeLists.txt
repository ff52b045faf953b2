# Every JSON output of gaittrust validated against its schema in docs/schemas/ (Debian's
# python3-jsonschema, scripts/install-deps.sh): outputs made here by the programs themselves.
add_test(NAME json_schemas
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_json_schemas.py
          $<TARGET_FILE:gaittrust> $<TARGET_FILE:gaittrust-gui> ${PROJECT_SOURCE_DIR})
set_tests_properties(json_schemas PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK xvfb)
gaittrust_label_directory_tests(python;gui)
