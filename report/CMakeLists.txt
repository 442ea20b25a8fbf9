# The report of a slice: its types, the closed sets of names, the strict JSON reader and writer,
# and the constraints its slice states. The tracer writes it, verify reads it; neither is needed
# to read one.
add_library(catena_report STATIC
  src/names.cpp
  src/report.cpp
  src/report_schema.cpp
  src/slice_constraints.cpp
)
add_library(catena::report ALIAS catena_report)
target_include_directories(catena_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catena_report PUBLIC catena_flags catena::robots nlohmann_json::nlohmann_json)
