catena_test(test_pave SOURCES test_pave.cpp LIBS catena::pave catena::verify catena::certify)
catena_test(test_undecided_reach SOURCES test_undecided_reach.cpp LIBS catena::pave)
