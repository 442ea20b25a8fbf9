catena_test(test_redundant SOURCES test_redundant.cpp LIBS catena::robots catena_test_oracles)
catena_test(test_kkt_systems SOURCES test_kkt_systems.cpp LIBS catena::robots)
