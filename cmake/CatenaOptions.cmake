# Compiler flags shared by every catena target, through the interface target catena_flags.
add_library(catena_flags INTERFACE)
# The headers are C++20 (std::bit_cast, concepts): whoever includes them, installed or not.
target_compile_features(catena_flags INTERFACE cxx_std_20)
target_compile_options(catena_flags INTERFACE -Wall -Wextra)

# The interval layer rounds with error-free transformations (see interval/README.md):
# no contraction of a*b+c into an fma behind our back, no value-changing optimisations.
target_compile_options(catena_flags INTERFACE -ffp-contract=off -fno-fast-math)

# Hardware fma makes the error-free product exact in one instruction; without it std::fma is
# glibc's exact software fma, slower but just as correct.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -mfma)
check_cxx_source_runs([=[
#include <cmath>
#include <immintrin.h>
int main() { volatile double a = 1.0 + 0x1p-30, b = 1.0 - 0x1p-30;
  __m128d r = _mm_fmadd_sd(_mm_set_sd(a), _mm_set_sd(b), _mm_set_sd(-1.0));
  return _mm_cvtsd_f64(r) == -0x1p-60 ? 0 : 1; }
]=] CATENA_HAVE_FMA)
unset(CMAKE_REQUIRED_FLAGS)
option(CATENA_USE_FMA "Compile with -mfma when the CPU has it" ${CATENA_HAVE_FMA})
if(CATENA_USE_FMA)
  target_compile_options(catena_flags INTERFACE -mfma)
endif()

if(CATENA_SANITIZE)
  target_compile_options(catena_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(catena_flags INTERFACE -fsanitize=address,undefined)
endif()
