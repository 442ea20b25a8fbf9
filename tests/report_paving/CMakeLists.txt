catena_test(test_paving_json SOURCES test_paving_json.cpp LIBS catena::report)
