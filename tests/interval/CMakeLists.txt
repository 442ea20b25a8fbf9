catena_test(test_rounding SOURCES test_rounding.cpp LIBS catena::interval)
