# The CDPR: robot files, the templated kineto-static model, its residual systems and the IK.
add_library(catena_robots STATIC
  src/robot.cpp
  src/json_input.cpp
  src/ideal.cpp
  src/ik.cpp
  src/minmax.cpp
  src/redundant.cpp
  src/ik_enumeration.cpp
  src/force_bound.cpp
  src/request.cpp
  src/model.cpp
  src/model_instances.cpp
)
add_library(catena::robots ALIAS catena_robots)
target_include_directories(catena_robots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_robots PUBLIC
  catena_flags
  catena::interval
  catena::solvers
  nlohmann_json::nlohmann_json
  Eigen3::Eigen
  PkgConfig::IPOPT
  catena_sundials
)
target_compile_definitions(catena_robots PUBLIC CATENA_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
catena_precompile(catena_robots ${CATENA_PCH_MODEL})
