// The C++ generation's extern "C" entry points, defined once for the whole program as the
// headers document: LAWGEN_GENERATED_EXTERN_C before including them.
#define LAWGEN_GENERATED_EXTERN_C
#include "registry.hpp"
