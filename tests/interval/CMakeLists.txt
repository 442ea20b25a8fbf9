catena_test(test_rounding SOURCES test_rounding.cpp LIBS catena::interval)
catena_test(test_inclusion SOURCES test_inclusion.cpp LIBS catena::interval)
