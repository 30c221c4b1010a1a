/* Every C99 function of generated/c99, compiled as C99 with external linkage (the headers'
   documented LAWGEN_GENERATED_C_API), for test_c99_matches_cxx.cpp to call. */
#define LAWGEN_GENERATED_C_API
#include "c99_all.h" /* every header of generated/c99, listed by CMake */
