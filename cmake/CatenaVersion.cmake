# cmake -DSOURCE_DIR=... -DVERSION=... -DOUT=... -P CatenaVersion.cmake: writes OUT, a source that
# defines catena::app::atlas::version() as "VERSION (git describe)", and touches it only when that
# changed, so that a commit is seen without rebuilding anything else.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR describe STREQUAL "")
  set(describe "no git")
endif()
set(text "namespace catena::app::atlas {\nconst char* version() { return \"${VERSION} (${describe})\"; }\n}\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
