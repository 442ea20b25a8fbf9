// One cable in its vertical plane: A at the origin, x horizontal towards B, z up.
//
//   irvine_end(Fx, Fz, L0, EA0, w)  -> CableEnd{x, z}: B of Irvine's elastic catenary
//   ideal_end(Fx, Fz, L0)           -> B of the ideal (massless, inextensible) cable
//   tension_b_sq(Fx, Fz)            = Fx^2 + Fz^2, the paper's H_j (tension at B, squared)
//   tension_a_sq(Fx, Fz, L0, w)     = Fx^2 + (Fz - w L0)^2 (tension at A, the largest, squared)
//   lowest_altitude(Fx, Fz, L0, EA0, w) : altitude of the cable's lowest point relative to A
//                                    (paper eq. (4); B itself when Fz <= 0, A when Fz >= w L0)
//
// (Fx, Fz) is the force the platform applies to the cable at B (the tension vector at B in the
// A -> B direction), Fx > 0; L0 the unstrained length; EA0 the axial stiffness; w = mu g.
// Every function is templated on the scalar T (double, Interval, Dual<...>, ...); the cable
// parameters are plain doubles.
//
// Where two equal formulas differ numerically we choose with selector_value(): each formula
// offered is an identity wherever it is defined, so for interval scalars the choice changes
// the tightness of the enclosure, never its validity.
#pragma once

#include <cmath>

#include "catena/interval/scalar.hpp"

namespace catena {

template <class T>
struct CableEnd {
  T x, z;
};

// Irvine's elastic catenary (model.md):
//   x_b = Fx L0/EA0 + (Fx/w) [asinh(Fz/Fx) - asinh(Fb/Fx)]
//   z_b = Fz L0/EA0 - w L0^2/(2 EA0) + (Ta - Tb)/w
// with Ta = sqrt(Fx^2 + Fz^2), Fb = Fz - w L0, Tb = sqrt(Fx^2 + Fb^2). Written as is, both
// differences cancel when w L0 is small against the tension and are 0/0 at w = 0.
template <class T>
CableEnd<T> irvine_end(const T& Fx, const T& Fz, const T& L0, double EA0, double w) {
  using std::asinh;
  using std::sqrt;
  const T Fb = Fz - w * L0;
  const T Ta = sqrt(sqr(Fx) + sqr(Fz));
  const T Tb = sqrt(sqr(Fx) + sqr(Fb));
  const T sum = Fz + Fb;  // = 2 Fz - w L0
  // (Ta - Tb)/w = (Ta^2 - Tb^2)/(w (Ta + Tb)) = (Fz - Fb)(Fz + Fb)/(w (Ta + Tb))
  //             = L0 (Fz + Fb)/(Ta + Tb): no cancellation, no division by w. With the elastic
  // terms, L0 (2 Fz - w L0)/(2 EA0), it gives z_b = L0 (Fz + Fb) (1/(2 EA0) + 1/(Ta + Tb)).
  const T z = L0 * sum * (1.0 / (2.0 * EA0)) + L0 * sum / (Ta + Tb);
  T x = Fx * L0 * (1.0 / EA0);
  if (w == 0.0) {
    // A weightless elastic cable is straight: x_b = Fx L0 (1/EA0 + 1/Ta) (z above holds as is).
    x = x + Fx * L0 / Ta;
    return {x, z};
  }
  // asinh(a) - asinh(b) = asinh(a sqrt(1 + b^2) - b sqrt(1 + a^2)) for all real a, b
  // (sinh(p - q) = sinh p cosh q - cosh p sinh q with p = asinh a, q = asinh b), and with
  // a = Fz/Fx, b = Fb/Fx:
  //   asinh(Fz/Fx) - asinh(Fb/Fx) = asinh(X),  X = (Fz Tb - Fb Ta)/Fx^2.
  // When Fz and Fb have the same sign that difference cancels; multiplying by the conjugate
  // (Fz Tb + Fb Ta), Fz^2 Tb^2 - Fb^2 Ta^2 = Fx^2 (Fz^2 - Fb^2), gives
  //   X = w L0 (Fz + Fb)/(Fz Tb + Fb Ta),
  // a quotient of same-sign terms. When Fz >= 0 >= Fb both terms of Fz Tb - Fb Ta are >= 0.
  const double sz = selector_value(Fz), sb = selector_value(Fb);
  T X;
  if (sz * sb > 0.0)
    X = (w * L0) * sum / (Fz * Tb + Fb * Ta);
  else
    X = (Fz * Tb - Fb * Ta) / sqr(Fx);
  // X is of the order of w L0 / T, asinh(X) is accurate relatively and dividing by w > 0 is exact
  // up to one rounding: nothing cancels however small w is (X/w stays finite as w -> 0).
  x = x + Fx * asinh(X) * (1.0 / w);
  return {x, z};
}

// The ideal cable: straight from A to B along the force, of length L0: B - A = L0 (Fx, Fz)/Ta.
template <class T>
CableEnd<T> ideal_end(const T& Fx, const T& Fz, const T& L0) {
  using std::sqrt;
  const T Ta = sqrt(sqr(Fx) + sqr(Fz));
  return {L0 * Fx / Ta, L0 * Fz / Ta};
}

// H_j: the squared tension at B, the quantity the paper bounds by T^2.
template <class T>
T tension_b_sq(const T& Fx, const T& Fz) {
  return sqr(Fx) + sqr(Fz);
}

// The squared tension at A, where it is largest: Fx^2 + (Fz - w L0)^2.
template <class T>
T tension_a_sq(const T& Fx, const T& Fz, const T& L0, double w) {
  return sqr(Fx) + sqr(Fz - w * L0);
}

// ---- piecewise functions over interval boxes ------------------------------------------------
// The range of a scalar's value (the innermost interval for nested duals): used to tell whether
// a box lies within one piece of a piecewise function.
inline Interval value_range(double x) { return Interval(x); }
inline Interval value_range(const Interval& x) { return x; }
template <class T, int N>
Interval value_range(const Dual<T, N>& x) { return value_range(x.a); }

// An enclosure of both arguments (values and every derivative).
inline double hull_of(double a, double) { return a; }  // points never straddle a break
inline Interval hull_of(const Interval& a, const Interval& b) { return hull(a, b); }
template <class T, int N>
Dual<T, N> hull_of(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r(hull_of(a.a, b.a));
  for (int k = 0; k < N; ++k) r.v[k] = hull_of(a.v[k], b.v[k]);
  return r;
}

// Altitude of the cable's lowest point relative to A (paper eq. (4)).
//   Fz <= 0:         the cable descends all along, the lowest point is B: z_b.
//   0 < Fz < w L0:   V(s) = Fz - w (L0 - s) vanishes at s* = L0 - Fz/w = -Fb/w, where
//                    z* = -w s*^2/(2 EA0) + (Fx - Tb)/w. Since Fx^2 - Tb^2 = -Fb^2,
//                    (Fx - Tb)/w = -Fb^2/(w (Fx + Tb)), so z* = -(Fb^2/w) (1/(2 EA0) + 1/(Fx + Tb)).
//   Fz >= w L0:      the cable rises all along, the lowest point is A: 0.
// The pieces join with equal values and first derivatives; a box that straddles a break gets the
// hull of the pieces it meets (each piece's formula is defined over the whole box).
template <class T>
T lowest_altitude(const T& Fx, const T& Fz, const T& L0, double EA0, double w) {
  using std::sqrt;
  const T Fb = Fz - w * L0;
  const Interval rz = value_range(Fz), rb = value_range(Fb);
  const bool meets_b = rz.lo() <= 0.0;                      // some Fz <= 0
  const bool meets_inner = rz.hi() > 0.0 && rb.lo() < 0.0;  // some 0 < Fz < w L0
  const bool meets_a = rb.hi() >= 0.0;                       // some Fz >= w L0
  auto inner = [&] {
    const T Tb = sqrt(sqr(Fx) + sqr(Fb));
    return -(sqr(Fb) * (1.0 / w)) * ((1.0 / (2.0 * EA0)) + 1.0 / (Fx + Tb));
  };
  T r{};
  bool have = false;
  auto add = [&](const T& piece) {
    r = have ? hull_of(r, piece) : piece;
    have = true;
  };
  if (meets_b) add(irvine_end(Fx, Fz, L0, EA0, w).z);
  if (meets_inner && w > 0.0) add(inner());
  if (meets_a) add(T(0.0));
  return r;
}

// The ideal cable is straight: its lowest point is its lower end.
template <class T>
T ideal_lowest_altitude(const T& Fx, const T& Fz, const T& L0) {
  const Interval rz = value_range(Fz);
  const T zb = ideal_end(Fx, Fz, L0).z;
  if (rz.hi() <= 0.0) return zb;
  if (rz.lo() >= 0.0) return T(0.0);
  return hull_of(zb, T(0.0));
}

}  // namespace catena
