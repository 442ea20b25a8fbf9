catena_test(test_ik_enumeration SOURCES test_ik_enumeration.cpp LIBS catena::robots)
