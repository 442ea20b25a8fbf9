// The model's instantiation catalogue: the scalars the toolkit evaluates the cable and the IK
// residuals in from many files, instantiated once in robots/src/model_instances.cpp rather than
// compiled again in each (extern template). Other scalars instantiate where they are used, as
// any template does; inline members may still be inlined at their call sites.
#pragma once

#include "catena/interval/dual.hpp"
#include "catena/interval/interval.hpp"
#include "catena/robots/cable.hpp"
#include "catena/robots/model.hpp"

// CATENA_MODEL_INSTANCES(extern, T) declares them, CATENA_MODEL_INSTANCES(, T) defines them.
#define CATENA_MODEL_INSTANCES(EXTERN, T)                                                            \
  EXTERN template CableEnd<T> irvine_end<T>(const T&, const T&, const T&, double, double);           \
  EXTERN template CableEnd<T> ideal_end<T>(const T&, const T&, const T&);                            \
  EXTERN template T lowest_altitude<T>(const T&, const T&, const T&, double, double);                \
  EXTERN template void CdprModel::cable_terms<T>(int, const T&, const T&, const T&, const T&, const T&, \
                                                 const T&, T*) const;                               \
  EXTERN template void CdprModel::ik_residuals<T>(const T*, const T&, const T&, const T&, T*) const; \
  EXTERN template T CdprModel::limit_residual<T>(const Limit&, const T*) const;

// The catalogue: double and Interval; the Jacobians in Dual<double, N> of the 6-cable IK and
// border systems (N = 18, 19, 20), of the 8-cable IK (24), of parameter derivatives (1) and of a
// cable's three unknowns (3); Dual<Interval, 20>; and the per-cable Hessian bounds'
// Dual<Dual<Interval, k>, k>, k = 1..6. Chosen as the scalars instantiated in four or more files.
#define CATENA_MODEL_CATALOGUE(EXTERN)                    \
  CATENA_MODEL_INSTANCES(EXTERN, double)                  \
  CATENA_MODEL_INSTANCES(EXTERN, Interval)                \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D1)       \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D3)       \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D18)      \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D19)      \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D20)      \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::D24)      \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DI20)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI1)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI2)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI3)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI4)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI5)     \
  CATENA_MODEL_INSTANCES(EXTERN, model_scalars::DDI6)

namespace catena {

namespace model_scalars {
using D1 = Dual<double, 1>;
using D3 = Dual<double, 3>;
using D18 = Dual<double, 18>;
using D19 = Dual<double, 19>;
using D20 = Dual<double, 20>;
using D24 = Dual<double, 24>;
using DI20 = Dual<Interval, 20>;
using DDI1 = Dual<Dual<Interval, 1>, 1>;
using DDI2 = Dual<Dual<Interval, 2>, 2>;
using DDI3 = Dual<Dual<Interval, 3>, 3>;
using DDI4 = Dual<Dual<Interval, 4>, 4>;
using DDI5 = Dual<Dual<Interval, 5>, 5>;
using DDI6 = Dual<Dual<Interval, 6>, 6>;
}  // namespace model_scalars

CATENA_MODEL_CATALOGUE(extern)

}  // namespace catena
