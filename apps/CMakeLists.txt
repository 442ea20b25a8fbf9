# The catena command: one file per subcommand (cmd_*.cpp), each registering itself; atlas/ holds
# the parts of `catena atlas`.
file(GLOB CATENA_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/atlas/*.cpp)
# The version an atlas names its slices by, from git at every build.
set(CATENA_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(catena_version BYPRODUCTS ${CATENA_VERSION_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${CATENA_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/CatenaVersion.cmake)
add_executable(catena main.cpp cli.cpp command.cpp output.cpp slice_args.cpp ${CATENA_COMMANDS} ${CATENA_VERSION_CPP})
add_dependencies(catena catena_version)
target_include_directories(catena PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(catena PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)  # the C API only
target_link_libraries(catena PRIVATE catena_flags catena::interval CLI11::CLI11 nlohmann_json::nlohmann_json MPI::MPI_C)
foreach(lib robots solvers report workspace verify pave certify)
  if(TARGET catena::${lib})
    target_link_libraries(catena PRIVATE catena::${lib})
  endif()
endforeach()
catena_precompile(catena ${CATENA_PCH_REPORT})
# Neither the generated version nor the parse of the command line (CLI11 alone) uses the model.
set_source_files_properties(${CATENA_VERSION_CPP} cli.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
