catena_test(test_workspace_report SOURCES test_report.cpp test_geometry.cpp LIBS catena::workspace)
catena_test(test_workspace_trace SOURCES test_trace.cpp LIBS catena::workspace catena::robots catena::verify)

# scripts/report-diff: a report is the same as itself with other timings, and differs from a copy
# with one coordinate changed in its last digit, at that path.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(report ${PROJECT_SOURCE_DIR}/tests/verify/data/mc_z2_subset.json)
  set(diff ${PROJECT_SOURCE_DIR}/scripts/report-diff)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME report_diff COMMAND sh -c "\
${Python3_EXECUTABLE} -c \"import json,sys; d=json.load(open(sys.argv[1])); d['timings']={'total': 1e9}; json.dump(d, open(sys.argv[2], 'w'))\" ${report} ${out}/timed.json && \
${Python3_EXECUTABLE} ${diff} ${report} ${out}/timed.json && \
${Python3_EXECUTABLE} -c \"import json,sys; d=json.load(open(sys.argv[1])); v=d['arcs'][1]['vertices'][3]; v['x']=v['x']*(1+2**-52); json.dump(d, open(sys.argv[2], 'w'))\" ${report} ${out}/moved.json && \
{ ${Python3_EXECUTABLE} ${diff} ${report} ${out}/moved.json > ${out}/moved.txt; test $? -eq 1; } && \
grep -q '^.arcs\\[1\\].vertices\\[3\\].x: ' ${out}/moved.txt")
endif()
