add_library(catena_interval
  src/interval.cpp
  src/elementary.cpp
  src/reverse.cpp
  src/mpfr_interval.cpp
  src/selftest.cpp
)
add_library(catena::interval ALIAS catena_interval)
target_include_directories(catena_interval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_interval PUBLIC catena_flags)
target_link_libraries(catena_interval PUBLIC Eigen3::Eigen PkgConfig::MPFR)
