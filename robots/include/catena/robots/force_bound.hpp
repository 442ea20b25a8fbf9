// The certificate of an outside cell: no force system of cables within the tension limit
// balances the platform anywhere in a cell [x0, x1] x [y0, y1] at altitude z (report/paving.hpp).
//
//   equilibrium_bound(model, x, y, z, T, tension_at_A, dir)
//                     an upper bound (outward rounded; +inf when unbounded) of
//                     max dir . (sum_i w_i + w_ext) over the poses of the cell and the admissible
//                     forces of every cable, w_i = (F_i, r_i x F_i)/(m g), w_ext = (f_ext, m_ext)/(m g).
//                     Equilibrium needs sum_i w_i + w_ext = 0, so a bound < 0 proves that no pose
//                     of the cell has an admissible IK solution.
//   force_radius(model, i, h, T, tension_at_A)
//                     T_i below: |F_i| <= T_i for every IK solution within the tension limit where
//                     h_i lies in h.
//   equilibrium_window(model)
//                     x0, x1, y0, y1: the bounding box of the points A_i - r_i, which holds every
//                     position where the horizontal forces balance (no horizontal external force;
//                     throws std::invalid_argument otherwise). Horizontal equilibrium is
//                     sum_i Fx_i u_i = f_ext,xy with u_i the horizontal unit vector from A_i to
//                     B_i = C + r_i and Fx_i > 0; with f_ext,xy = 0 it says 0 = sum_i lambda_i
//                     ((A_i - r_i) - C)_xy, lambda_i = Fx_i/d_i > 0, so C_xy is a convex
//                     combination of the (A_i - r_i)_xy (a vertical cable, d_i = 0, puts C at
//                     A_i - r_i itself). The box is widened by an ulp for the rounded differences.
//   cable_cannot_reach(model, i, x, y, z, T, L_max)
//                     true when the chord |B_i - A_i| exceeds, over the whole cell, the longest
//                     that cable i with L0 <= L_max and the tension limit can stretch.
//
// Admissible forces of cable i, (Fx, Fz) in its vertical plane (model.md), form a sector that
// every IK solution within the limit lies in:
//  - Fx >= 0.
//  - Fz >= -s Fx, s = -h/d the slope of the chord from B up to A: the catenary is convex (dz/dx =
//    V/H with H > 0 and V increasing along the cable, from A to B), so its slope at B, the end
//    where the slope is largest, is at least the chord's: Fz/Fx >= h/d. Ideal cables: equality.
//  - |F| <= T_i. Tension at B (the paper's H): T_i = T. Tension at A, T_A <= T: where h < 0
//    over the cell, B below A means Fz < w L0/2, so |Fz - w L0| > |Fz| and T_B < T_A <= T.
//    Elsewhere, integrating dT/ds = w V/T and dz/ds = V/EA0 + V/T along the cable gives
//    T_B - T_A = w h - (w L0/EA0)(Fz - w L0/2), and h >= 0 means Fz >= w L0/2, so
//    T_B <= T + w max(h, 0): T_i = T + w sup(h), finite (w = 0 for ideal cables).
// The force of cable i on the platform is F_i = -(Fx u_x, Fx u_y, Fz), so
// dir . w_i = a Fx + b Fz with g = dir_f + dir_m x r_i, a = -(g_x u_x + g_y u_y)/(m g),
// b = -g_z/(m g). Over the sector its maximum is T_i max(0, b, (a - s b)/sqrt(1 + s^2)) (the
// vertical edge, the chord edge), or T_i sqrt(a^2 + b^2) when (a, b) lies in the sector's cone
// {a >= 0, b + s a >= 0}. With a, b, s enclosed over the cell by intervals, the upper bound of each
// term bounds that maximum; the sum over cables bounds the max over the product of the sectors.
//
// Reach: the cable stretches to at most L0 (1 + max tension/EA0) (strain = tension/EA0) and
// the chord is no longer than the cable. The tension is largest at an end; with Fx <= T,
// |Fz| <= T + w L0 and |Fz - w L0| <= T + w L0 under either tension form, the largest is at most
// sqrt(T^2 + (T + w L0)^2): reach <= L_max (1 + sqrt(T^2 + (T + w L_max)^2)/EA0), increasing in
// L0. Ideal cables: the chord is L0 <= L_max.
#pragma once

#include <array>

#include "catena/interval/interval.hpp"
#include "catena/robots/model.hpp"

namespace catena {

Interval force_radius(const CdprModel& model, int i, const Interval& h, double T, bool tension_at_A);

double equilibrium_bound(const CdprModel& model, const Interval& x, const Interval& y, double z, double T,
                         bool tension_at_A, const std::array<double, 6>& dir);

std::array<double, 4> equilibrium_window(const CdprModel& model);

bool cable_cannot_reach(const CdprModel& model, int i, const Interval& x, const Interval& y, double z, double T,
                        double L_max);

}  // namespace catena
