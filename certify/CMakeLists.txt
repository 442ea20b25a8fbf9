# A certified trace: the tracer, then verify on its report, with the verdicts written back into
# it (certify.hpp). The one place where the tracer and verify meet.
add_library(catena_certify STATIC src/certify.cpp)
add_library(catena::certify ALIAS catena_certify)
target_include_directories(catena_certify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_certify PUBLIC catena_flags catena::workspace catena::verify)
