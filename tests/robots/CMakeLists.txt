catena_test(test_cable SOURCES test_cable.cpp LIBS catena::robots)
