# Precompiled headers, off by default. Eigen, the model's templates and the report's types are
# then parsed once per target instead of once per file: 2 to 3 s less for a light file compiled
# alone (verify/src/whole.cpp 4.5 s against 1.9 s), 9 s less for workspace/src/redundant_tracer.cpp.
# But a fresh build of the catena command on 2 cores takes longer with them (8.9 min against
# 8.0 min): each header costs about 15 s per target, and two heavy files compiled side by side
# are slower with a header loaded. A file must include what it uses either way.
option(CATENA_PCH "Precompile the headers shared by a target's files" OFF)

# The headers of the model and of the tracer's report, on top of Eigen.
set(CATENA_PCH_MODEL <Eigen/Dense> <catena/robots/model.hpp>)
set(CATENA_PCH_REPORT ${CATENA_PCH_MODEL} <catena/report/report.hpp>)

# catena_precompile(TARGET HEADERS...): TARGET's files see HEADERS precompiled.
function(catena_precompile target)
  if(CATENA_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# catena_precompile_like(TARGET HOST): TARGET reuses HOST's precompiled header; both must be
# compiled with the same options (GCC refuses a header built otherwise, -Winvalid-pch says so).
function(catena_precompile_like target host)
  if(CATENA_PCH)
    target_precompile_headers(${target} REUSE_FROM ${host})
  endif()
endfunction()
