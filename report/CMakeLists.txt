# The report of a slice and the paving of one: their types, the closed sets of names, their strict
# JSON readers and writers, and the constraints a slice states. The tracer and the paver write
# them, verify reads them; neither is needed to read one.
add_library(catena_report STATIC
  src/names.cpp
  src/paving.cpp
  src/paving_schema.cpp
  src/report.cpp
  src/report_schema.cpp
  src/slice_constraints.cpp
)
add_library(catena::report ALIAS catena_report)
target_include_directories(catena_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_report PUBLIC catena_flags catena::robots nlohmann_json::nlohmann_json)
