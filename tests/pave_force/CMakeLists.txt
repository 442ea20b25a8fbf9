catena_test(test_force_bound SOURCES test_force_bound.cpp LIBS catena::pave catena::robots)
