// The prepare/eval_prepared pair of every generated law of the registry this test binary is
// compiled against, for double and float, in the registry's order (the registry's tables hold
// eval only).
#pragma once

#include "registry.hpp"

namespace lawgen {

template <typename Scalar>
struct LawPrepared {
  int num_coeffs;
  void (*prepare)(const Scalar*, Scalar*);
  void (*eval_prepared)(const Scalar*, const Scalar*, const Scalar*, const Scalar*, Scalar*, Scalar*);
};
#define LAWGEN_LAW_PREPARED(ns) \
  {lawgen_generated::ns::kNumCoeffs, &lawgen_generated::ns::prepare<Scalar>, &lawgen_generated::ns::eval_prepared<Scalar>},
template <typename Scalar>
inline const LawPrepared<Scalar> kLawsPrepared[] = {LAWGEN_GENERATED_LAWS(LAWGEN_LAW_PREPARED)};
#undef LAWGEN_LAW_PREPARED

}  // namespace lawgen
