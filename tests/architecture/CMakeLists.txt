# The architecture's two rules, checked from the sources (docs/architecture.md, "Rooms of core/"):
# no include points up the room order or across the layers, and the room table names every file.
add_test(NAME include_layers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_names_every_file
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture_doc.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(include_layers architecture_names_every_file PROPERTIES LABELS unit)
