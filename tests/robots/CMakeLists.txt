catena_test(test_cable SOURCES test_cable.cpp LIBS catena::robots)
catena_test(test_model SOURCES test_model.cpp LIBS catena::robots)
