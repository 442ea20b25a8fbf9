# The seeded mutation fuzzer of the robot-file and report readers (corpus in corpus/).
catena_test(test_fuzz_readers SOURCES test_fuzz_readers.cpp LIBS catena::robots catena::workspace)
