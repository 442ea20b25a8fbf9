# cmake -DBUILD=<catena build> -DWORK=<folder> -DSOURCE=<repository> -DCLI=<catena> -P pip_install.cmake
# `pip install .` as a user does it, into a fresh virtual environment (Debian's python3 with its
# numpy; nanobind and scikit-build-core fetched by pip's build isolation), with the CMake package
# of this build installed into WORK/prefix: the extension links those libraries, which are not
# compiled again (checked in pip's build log). Then the installed package traces the default slice
# in floating point and must find what the command finds.
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/CatenaCheck.cmake)

set(prefix ${WORK}/prefix)
set(venv ${WORK}/venv)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
run(/usr/bin/python3 -m venv --system-site-packages ${venv})
if(LAUNCHER)
  set(ENV{CMAKE_CXX_COMPILER_LAUNCHER} ${LAUNCHER})
endif()
run(${venv}/bin/python -m pip install --disable-pip-version-check -v ${SOURCE}
    --config-settings=cmake.define.CMAKE_PREFIX_PATH=${prefix} --config-settings=build-dir=${WORK}/build)
file(WRITE ${WORK}/pip.log "${out}")
# pip's log shows the backend's output only at some verbosities: the build folder says it instead.
file(STRINGS ${WORK}/build/CMakeCache.txt found REGEX "^catena_DIR:PATH=")
if(NOT found STREQUAL "catena_DIR:PATH=${prefix}/lib/cmake/catena")
  message(FATAL_ERROR "pip install did not use the installed catena package (${found})")
endif()
file(GLOB_RECURSE compiled ${WORK}/build/*.o)
list(FILTER compiled INCLUDE REGEX "/catena_[a-z]+\\.dir/")
if(compiled)
  message(FATAL_ERROR "pip install compiled the catena libraries again: ${compiled}")
endif()
# Run from WORK, not the repository, so that the installed package is the one imported.
execute_process(COMMAND ${venv}/bin/python -c
  "import catena, json; r = catena.trace('marionet-crane', certified=False); print(catena.__file__); print(len(r.arcs), len(r.end_points))"
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package failed: ${err}")
endif()
if(NOT out MATCHES "^${venv}/lib/")
  message(FATAL_ERROR "imported catena from elsewhere than the fresh environment: ${out}")
endif()
command_float_trace(${CLI} ${WORK})
if(NOT out MATCHES "\n${arcs} ${ends}\n")
  message(FATAL_ERROR "the installed package's trace differs from the command's (${arcs} arcs, ${ends} end-points): ${out}")
endif()
message(STATUS "pip install: ${out}")
