# The Python package catena: the extension catena._catena (nanobind) and the pure-Python modules
# of python/catena. Two ways in:
#  - a target of the main build (the top-level CMakeLists.txt adds this folder): the package is
#    assembled in <build>/python/catena, for the test suite (PYTHONPATH=<build>/python);
#  - the project of `pip install .` (scikit-build-core, pyproject.toml): it links an installed
#    catena CMake package when one is given (--config-settings=cmake.define.CMAKE_PREFIX_PATH=<prefix>), and
#    otherwise builds the libraries from this repository (add_subdirectory of the parent folder).
cmake_minimum_required(VERSION 3.25)
project(catena_python LANGUAGES CXX)

if(NOT TARGET catena::workspace)
  find_package(catena CONFIG QUIET)
  if(catena_FOUND)
    message(STATUS "catena: the Python extension links the installed package ${catena_DIR}")
  else()
    foreach(opt CATENA_BUILD_TESTS CATENA_BUILD_BENCH CATENA_BUILD_APPS CATENA_INSTALL)
      set(${opt} OFF CACHE BOOL "" FORCE)
    endforeach()
    set(CATENA_BUILD_PYTHON OFF CACHE STRING "" FORCE)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. catena)
  endif()
  set(CATENA_PYTHON_STANDALONE ON)
endif()

# nanobind comes with the Python it is installed in.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                  OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nanobind_missing ERROR_QUIET)
endif()
if(NOT Python_FOUND OR nanobind_missing)
  if(CATENA_BUILD_PYTHON STREQUAL "ON" OR CATENA_PYTHON_STANDALONE)
    message(FATAL_ERROR "catena: the Python package needs Python with nanobind (scripts/setup makes build/venv)")
  endif()
  message(STATUS "catena: no Python with nanobind (Python_EXECUTABLE=${Python_EXECUTABLE}): no Python package")
  return()
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_catena NB_STATIC
  src/module.cpp
  src/robot.cpp
  src/ik.cpp
  src/report.cpp
  src/trace.cpp
  src/verify.cpp
  src/paving.cpp
)
target_link_libraries(_catena PRIVATE catena::workspace catena::verify catena::certify)
foreach(lib paving)
  if(TARGET catena::${lib})
    target_link_libraries(_catena PRIVATE catena::${lib})
    target_compile_definitions(_catena PRIVATE CATENA_HAVE_${lib})
  endif()
endforeach()

set(package_files __init__.py figures.py py.typed)
# Type stubs (catena/_catena.pyi) generated from the module itself, so that they cannot drift.
if(CATENA_PYTHON_STANDALONE)
  install(TARGETS _catena LIBRARY DESTINATION catena)
  file(GLOB robots ${CMAKE_CURRENT_SOURCE_DIR}/../robots/*.json)
  install(FILES ${robots} DESTINATION catena/robots)
  nanobind_add_stub(catena_stub INSTALL_TIME MODULE catena._catena OUTPUT catena/_catena.pyi PYTHON_PATH ".")
else()
  # The package assembled in the build tree: modules, robots and the extension side by side.
  set(pkg ${CMAKE_CURRENT_BINARY_DIR}/catena)
  set_target_properties(_catena PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${pkg})
  set(copied)
  foreach(f ${package_files})
    add_custom_command(OUTPUT ${pkg}/${f} DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catena/${f}
                       COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/catena/${f} ${pkg}/${f})
    list(APPEND copied ${pkg}/${f})
  endforeach()
  file(GLOB robots CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/../robots/*.json)
  foreach(r ${robots})
    get_filename_component(name ${r} NAME)
    add_custom_command(OUTPUT ${pkg}/robots/${name} DEPENDS ${r}
                       COMMAND ${CMAKE_COMMAND} -E copy ${r} ${pkg}/robots/${name})
    list(APPEND copied ${pkg}/robots/${name})
  endforeach()
  add_custom_target(catena_python_files ALL DEPENDS ${copied})
  add_dependencies(_catena catena_python_files)
  nanobind_add_stub(catena_stub MODULE catena._catena OUTPUT ${pkg}/_catena.pyi
                    PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} DEPENDS _catena)

  # The pytest suite (python/tests: the package against the command), and `pip install .` into
  # a fresh virtual environment, linking the CMake package this build installs (pip_install.cmake).
  if(CATENA_BUILD_TESTS AND TARGET catena)
    add_test(NAME python_pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_pytest PROPERTIES TIMEOUT 900 ENVIRONMENT
                         "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CATENA_CLI=$<TARGET_FILE:catena>;MPLBACKEND=Agg")
    add_test(NAME python_pip_install
             COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pip
                     -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/.. -DCLI=$<TARGET_FILE:catena>
                     -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.cmake)
    set_tests_properties(python_pip_install PROPERTIES TIMEOUT 1200 RESOURCE_LOCK install_prefix)
  endif()
endif()
