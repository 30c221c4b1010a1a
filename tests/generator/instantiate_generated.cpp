// Compiled by the generated_headers_compile_strict_* tests with -Werror and every warning that
// matters for embedded code: instantiates each generated function for LAWGEN_TEST_SCALAR.
#include "registry.hpp"

#ifndef LAWGEN_TEST_SCALAR
#error "define LAWGEN_TEST_SCALAR"
#endif

#define LAWGEN_INSTANTIATE_PLANT(ns)                                                              \
  template void lawgen_generated::ns::rhs<LAWGEN_TEST_SCALAR>(                                  \
      const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*);
#define LAWGEN_INSTANTIATE_LAW(ns)                                                                \
  template void lawgen_generated::ns::eval<LAWGEN_TEST_SCALAR>(                                 \
      const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*, \
      LAWGEN_TEST_SCALAR*);                                                                       \
  template void lawgen_generated::ns::monitors<LAWGEN_TEST_SCALAR>(                             \
      const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*); \
  template void lawgen_generated::ns::ctrl_init<LAWGEN_TEST_SCALAR>(const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*);

#define LAWGEN_INSTANTIATE_MAPS(ns)                                                               \
  template void lawgen_generated::ns::design_state_from_plant<LAWGEN_TEST_SCALAR>(                \
      const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*);                  \
  template void lawgen_generated::ns::plant_state_from_design<LAWGEN_TEST_SCALAR>(                \
      const LAWGEN_TEST_SCALAR*, const LAWGEN_TEST_SCALAR*, LAWGEN_TEST_SCALAR*);

LAWGEN_GENERATED_PLANTS(LAWGEN_INSTANTIATE_PLANT)
LAWGEN_GENERATED_LAWS(LAWGEN_INSTANTIATE_LAW)
LAWGEN_GENERATED_DESIGN_MAPS(LAWGEN_INSTANTIATE_MAPS)
