# The instruction set fprm is compiled for: FPRM_ARCH (docs/building.md).
#   auto (default): -march=x86-64-v3 (AVX2, FMA, BMI2: Intel from Haswell, AMD from Zen) when the
#     compiler accepts it and the machine that builds can run it, else the compiler's default.
#     The mechanics' Eigen products, most of a plan's time, are ~1.5x faster with it.
#   empty: the compiler's default (x86-64, SSE2), for a build that must run on any x86-64.
#   anything else: passed as -march (e.g. native).
# Whatever the instruction set, code that shares Eigen objects must agree on two things, and
# fprm's targets require them of the code that uses them (docs/library.md, "Building"):
# - the alignment of fixed-size objects inside structures: 16 bytes, as in an SSE2 build and in
#   Debian's FCL and OMPL (EIGEN_MAX_ALIGN_BYTES=16);
# - how the heap memory of dynamic ones is freed: with AVX, Eigen 3.4 allocates it 32-byte
#   aligned by its own scheme even then, and an SSE2 build would hand that pointer to free().
#   EIGEN_MALLOC_ALREADY_ALIGNED=0 makes every build use Eigen's scheme, whose free does not
#   depend on the alignment (as it already does under AddressSanitizer).
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)

set(FPRM_ARCH "auto" CACHE STRING
  "-march for fprm: auto (x86-64-v3 where the building machine runs it), empty, or a -march value")

set(FPRM_MARCH "")
if(FPRM_ARCH STREQUAL "auto")
  if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    check_cxx_compiler_flag(-march=x86-64-v3 FPRM_COMPILER_HAS_X86_64_V3)
    if(FPRM_COMPILER_HAS_X86_64_V3)
      set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
      check_cxx_source_runs([[
        int main() {
          __builtin_cpu_init();
          return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                         __builtin_cpu_supports("bmi2")
                     ? 0
                     : 1;
        }]] FPRM_MACHINE_RUNS_X86_64_V3)
      unset(CMAKE_REQUIRED_FLAGS)
      if(FPRM_MACHINE_RUNS_X86_64_V3)
        set(FPRM_MARCH x86-64-v3)
      endif()
    endif()
  endif()
elseif(NOT FPRM_ARCH STREQUAL "")
  set(FPRM_MARCH ${FPRM_ARCH})
endif()

if(FPRM_MARCH)
  add_compile_options(-march=${FPRM_MARCH})
  message(STATUS "fprm: compiling for -march=${FPRM_MARCH}")
else()
  message(STATUS "fprm: compiling for the compiler's default instruction set")
endif()
set(FPRM_EIGEN_ALIGNMENT EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=0)
add_compile_definitions(${FPRM_EIGEN_ALIGNMENT})
