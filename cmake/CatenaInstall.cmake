# The CMake package: `cmake --install` puts the headers, the libraries and catenaConfig.cmake, so
# that another project writes find_package(catena CONFIG REQUIRED) and links catena::workspace.
#
# catena_install() is called once, at the end of the top-level CMakeLists.txt: it installs the
# library of every top-level folder (folder <name>, target catena_<name>, exported as
# catena::<name>), so a library added to the build is installed without a line of its own. A
# folder's public headers are its include/ folder, used from the source tree in the build and
# from <prefix>/include once installed.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set(CATENA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/catena)

# The entries of a target's interface property that match `regex` are kept for the build only.
function(catena_build_only target property regex)
  get_target_property(values ${target} ${property})
  if(NOT values)
    return()
  endif()
  set(kept)
  foreach(v ${values})
    if(v MATCHES "${regex}" AND NOT v MATCHES "^\\$<")
      list(APPEND kept "$<BUILD_INTERFACE:${v}>")
    else()
      list(APPEND kept "${v}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES ${property} "${kept}")
endfunction()

function(catena_install)
  set(libs)
  set(include_dirs)
  get_property(folders DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
  foreach(folder ${folders})
    get_filename_component(dir ${folder} NAME)
    set(t catena_${dir})
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(STATIC|SHARED)_LIBRARY$")
      continue()
    endif()
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${dir})
    # Source-tree include folders are for the build only; installed, the headers are in include/.
    get_target_property(inc ${t} INTERFACE_INCLUDE_DIRECTORIES)
    foreach(d ${inc})
      if(d MATCHES "/include$" AND IS_DIRECTORY ${d}/catena)
        list(APPEND include_dirs ${d}/catena)
      endif()
    endforeach()
    catena_build_only(${t} INTERFACE_INCLUDE_DIRECTORIES ".")
    set_property(TARGET ${t} APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    # The compiled-in robots folder is the source tree's; an installed package names its own
    # (catena_ROBOTS_DIR in catenaConfig.cmake) instead.
    catena_build_only(${t} INTERFACE_COMPILE_DEFINITIONS "^CATENA_ROBOTS_DIR=")
    list(APPEND libs ${t})
  endforeach()

  # Warnings are this project's business; the floating-point flags (no contraction, no fast
  # math) go with the headers, whose inline interval code relies on them.
  catena_build_only(catena_flags INTERFACE_COMPILE_OPTIONS "^-W")
  set_target_properties(catena_flags PROPERTIES EXPORT_NAME flags)
  set_target_properties(catena_sundials PROPERTIES EXPORT_NAME sundials)

  install(TARGETS ${libs} catena_flags catena_sundials EXPORT catenaTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  foreach(d ${include_dirs})
    install(DIRECTORY ${d} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  file(GLOB robot_files ${PROJECT_SOURCE_DIR}/robots/*.json)
  install(FILES ${robot_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/catena/robots)
  if(TARGET catena)
    install(TARGETS catena RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(EXPORT catenaTargets NAMESPACE catena:: DESTINATION ${CATENA_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/catenaConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/catenaConfig.cmake
                                INSTALL_DESTINATION ${CATENA_INSTALL_CMAKEDIR}
                                PATH_VARS CMAKE_INSTALL_DATADIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/catenaConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/catenaConfig.cmake ${PROJECT_BINARY_DIR}/catenaConfigVersion.cmake
          DESTINATION ${CATENA_INSTALL_CMAKEDIR})
endfunction()
