# The catena command against bad input (its own runs, bounded by timeout).
if(TARGET catena)
  catena_test(test_cli_input SOURCES test_cli_input.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(test_cli_input PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  add_dependencies(test_cli_input catena)
endif()
