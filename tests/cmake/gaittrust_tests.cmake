# Labels for ctest -L (docs/testing.md): unit, gui, sim, ros, python, slow, threads, physics. The CI's
# sanitizer stages select by label and build only what those tests run.
#
# gaittrust_discover_tests(TARGET LABEL <label> [THREADS <regex>] [DISCOVERY_TIMEOUT <s>])
# discovers a GoogleTest executable's tests with LABEL; the tests whose full name matches the
# THREADS regex also get `threads` (the ThreadSanitizer stage runs those). The name match runs
# when ctest reads the discovered list, so it sees every test, however it was declared.
function(gaittrust_discover_tests target)
  cmake_parse_arguments(arg "" "LABEL;THREADS;DISCOVERY_TIMEOUT" "" ${ARGN})
  set(timeout "")
  if(arg_DISCOVERY_TIMEOUT)
    set(timeout DISCOVERY_TIMEOUT ${arg_DISCOVERY_TIMEOUT})
  endif()
  gtest_discover_tests(${target} PROPERTIES LABELS ${arg_LABEL} ${timeout})
  if(arg_THREADS)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_threads_label.cmake)
    file(WRITE ${script}
      "foreach(t IN LISTS ${target}_TESTS)\n"
      "  if(t MATCHES \"${arg_THREADS}\")\n"
      "    set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${arg_LABEL};threads\")\n"
      "  endif()\n"
      "endforeach()\n")
    # After gtest_discover_tests' own include file, which sets ${target}_TESTS.
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

# Every test of this directory declared so far with add_test gets these labels.
function(gaittrust_label_directory_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests)
    set_tests_properties(${tests} PROPERTIES LABELS "${ARGN}")
  endif()
endfunction()
