# cmake -DBUILD=<catena build> -DWORK=<folder> -DPROJECT=<consumer source> -DCLI=<catena> -P run.cmake
# Installs the build into WORK/prefix, builds the consumer against it, runs it and checks that it
# found what the catena command finds for the same slice.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/CatenaCheck.cmake)

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${prefix} ${WORK}/consumer)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f include/catena/workspace/tracer.hpp lib/cmake/catena/catenaConfig.cmake share/catena/robots/marionet-crane.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "cmake --install did not put ${f}")
  endif()
endforeach()
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${PROJECT} -B ${WORK}/consumer -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} ${launcher})
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/consumer)
message(STATUS "consumer: ${out}")
# The command's floating-point trace of the same slice: the same counts.
command_float_trace(${CLI} ${WORK})
if(NOT out MATCHES "MARIONET-CRANE: L0_1 [0-9.]+ m at \\(2, 8, 2\\); ${arcs} arcs, ${ends} end-points, area [0-9.]+ m\\^2; end-points certified ${ends}")
  message(FATAL_ERROR "the consumer's output does not match the command's trace (${arcs} arcs, ${ends} end-points): ${out}")
endif()
