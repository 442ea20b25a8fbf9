catena_test(test_pave SOURCES test_pave.cpp LIBS catena::pave catena::verify catena::certify)
