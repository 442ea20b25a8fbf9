# Every dependency is a Debian package installed by scripts/setup.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.10 REQUIRED)
if(CATENA_BUILD_APPS)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(MPI REQUIRED COMPONENTS C)  # catena atlas under mpirun
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(CATENA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# SUNDIALS 6: plain libraries (Debian's CMake config drags in MPI targets we do not use).
find_path(SUNDIALS_INCLUDE_DIR kinsol/kinsol.h REQUIRED)
find_library(SUNDIALS_KINSOL sundials_kinsol REQUIRED)
find_library(SUNDIALS_CVODES sundials_cvodes REQUIRED)
find_library(SUNDIALS_NVEC sundials_nvecserial REQUIRED)
# An installed catena finds them again (catenaConfig.cmake: catena::sundials_libraries).
add_library(catena_sundials INTERFACE)
target_include_directories(catena_sundials INTERFACE $<BUILD_INTERFACE:${SUNDIALS_INCLUDE_DIR}>)
target_link_libraries(catena_sundials INTERFACE
  $<BUILD_INTERFACE:${SUNDIALS_KINSOL};${SUNDIALS_CVODES};${SUNDIALS_NVEC}>
  $<INSTALL_INTERFACE:catena::sundials_libraries>)

find_package(Boost 1.74 QUIET)   # header-only Boost.Interval, benchmarks only
