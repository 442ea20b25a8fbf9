// Built only for the suites' precompiled header (tests/CMakeLists.txt, catena_test_pch); its
// main is gtest_main's, with no test.
