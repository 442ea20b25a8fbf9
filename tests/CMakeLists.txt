include(GoogleTest)

# The suites test the libraries, which keep the build type's optimisation. The suites' own code
# (fixtures, oracles, the solver templates a test instantiates) compiles at -O1 in a release
# build: it cuts the suites' compile time by a third and leaves their run time as it was.
set(CATENA_TEST_OPTIMIZE -O1 CACHE STRING "Optimisation of the test suites' own code in a release build")
function(catena_test_optimize target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:${CATENA_TEST_OPTIMIZE}>)
endfunction()

# catena_test(NAME SOURCES... LIBS...): one GoogleTest executable, registered with ctest.
function(catena_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE catena_flags ${T_LIBS} GTest::gtest GTest::gtest_main)
  catena_test_optimize(${name})
  target_compile_definitions(${name} PRIVATE CATENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CATENA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The suites on the model share one precompiled header (catena_test_pch below).
  foreach(lib catena::robots catena::report catena::workspace catena::verify catena::pave catena::certify
              catena_test_oracles)
    if(lib IN_LIST T_LIBS)
      catena_precompile_like(${name} catena_test_pch)
      break()
    endif()
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

# The host of the suites' precompiled header, compiled as they are: an executable (-fPIE) with
# catena_test's definitions, on the model (every suite that reuses it links catena::robots).
if(CATENA_PCH)
  add_executable(catena_test_pch ${CMAKE_CURRENT_SOURCE_DIR}/common/pch_host.cpp)
  target_link_libraries(catena_test_pch PRIVATE catena_flags catena::robots GTest::gtest GTest::gtest_main)
  target_compile_definitions(catena_test_pch PRIVATE CATENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     CATENA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catena_test_optimize(catena_test_pch)
  catena_precompile(catena_test_pch ${CATENA_PCH_MODEL} <gtest/gtest.h>)
endif()

file(GLOB CATENA_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${CATENA_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
