catena_test(test_rounding SOURCES test_rounding.cpp LIBS catena::interval)
catena_test(test_inclusion SOURCES test_inclusion.cpp LIBS catena::interval)
catena_test(test_reverse SOURCES test_reverse.cpp LIBS catena::interval)
catena_test(test_dual SOURCES test_dual.cpp LIBS catena::interval)
catena_test(test_eigen SOURCES test_eigen.cpp LIBS catena::interval)
catena_test(test_mpfr_interval SOURCES test_mpfr_interval.cpp LIBS catena::interval)
catena_test(test_set_ops SOURCES test_set_ops.cpp LIBS catena::interval)

# The optimisation-level test: the interval layer's sources (no MPFR part) compiled twice, at
# -O0 and -O3, each into its own shared library with hidden symbols, so that neither borrows the
# other's (or the main library's) copies of the inline functions.
get_target_property(_interval_src catena_interval SOURCES)
list(FILTER _interval_src EXCLUDE REGEX "mpfr_interval")
list(TRANSFORM _interval_src PREPEND ${PROJECT_SOURCE_DIR}/interval/)
foreach(level O0 O3)
  add_library(catena_ops_${level} SHARED opt_level_ops.cpp ${_interval_src})
  target_include_directories(catena_ops_${level} PRIVATE ${PROJECT_SOURCE_DIR}/interval/include)
  target_link_libraries(catena_ops_${level} PRIVATE catena_flags Eigen3::Eigen)
  target_compile_definitions(catena_ops_${level} PRIVATE CATENA_OPS_NAME=catena_ops_${level})
  target_compile_options(catena_ops_${level} PRIVATE -${level})
  set_target_properties(catena_ops_${level} PROPERTIES CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
endforeach()
catena_test(test_opt_levels SOURCES test_opt_levels.cpp LIBS catena::interval catena_ops_O0 catena_ops_O3)
