# evo's result zip read back as evo reads it (Python's zipfile + numpy, Debian's python3-numpy):
# the layout of file_interface.save_res_file and numbers recomputed from the stored arrays.
add_test(NAME evo_result_zip
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_evo_result_zip.py
          $<TARGET_FILE:gaittrust> ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(evo_result_zip PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
gaittrust_label_directory_tests(python)
