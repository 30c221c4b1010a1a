// The float instantiations of every generated plant and law of the registry this test binary is
// compiled against (the registry's tables hold the double ones), in the registry's order.
#pragma once

#include "registry.hpp"

namespace lawgen {

struct PlantF32 {
  void (*rhs)(const float*, const float*, const float*, float*);
};
struct LawF32 {
  void (*eval)(const float*, const float*, const float*, float*, float*);
  void (*monitors)(const float*, const float*, const float*, float*);
  void (*ctrl_init)(const float*, float*);
};
#define LAWGEN_PLANT_F32(ns) PlantF32{&lawgen_generated::ns::rhs<float>},
#define LAWGEN_LAW_F32(ns) \
  LawF32{&lawgen_generated::ns::eval<float>, &lawgen_generated::ns::monitors<float>, &lawgen_generated::ns::ctrl_init<float>},
inline const PlantF32 kPlantsF32[] = {LAWGEN_GENERATED_PLANTS(LAWGEN_PLANT_F32)};
inline const LawF32 kLawsF32[] = {LAWGEN_GENERATED_LAWS(LAWGEN_LAW_F32)};
#undef LAWGEN_PLANT_F32
#undef LAWGEN_LAW_F32

}  // namespace lawgen
