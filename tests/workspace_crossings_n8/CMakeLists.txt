# Crossings of arcs for n > 6 cables (workspace/src/redundant_crossings.hpp), proven again by verify/.
if(TARGET catena::verify)
  catena_test(test_workspace_crossings_n8 SOURCES test_crossings_n8.cpp
              LIBS catena::verify catena::workspace catena::robots)
endif()
