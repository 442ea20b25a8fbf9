// The kineto-static model of a suspended CDPR at a fixed platform orientation (model.md).
//
//   struct CdprModel(robot [, rpy])  doubles: A_i, b_i, r_i = R b_i, per-cable EA0_i, w_i, ideal_i,
//                     mass, com, g, the external wrench (force, moment at C, world frame; gravity
//                     by default), R = Rz(yaw) Ry(pitch) Rx(roll).
//   geometry(i, x, y, z) -> CableGeometry<T>{d, h, ux, uy}: d_i = |(B_i - A_i)_xy|,
//                     h_i = (B_i - A_i)_z, u_i = (B_i - A_i)_xy / d_i, with B_i = C + R b_i.
//   cable_end(i, Fx, Fz, L0) -> CableEnd<T>: Irvine's catenary or the ideal cable.
//   cable_terms(i, Fx, Fz, L0, x, y, z, t)  cable i's 2 residuals and its share of the 6 equilibrium rows.
//   ik_residuals(q, x, y, z, f)     the 2n + 6 IK residuals at C = (x, y, z): the sum of the cable terms.
//   limit_residual(limit, q)        one leading constraint (tension, length or altitude).
//
// Unknowns q (3n): q[3i] = Fx_i, q[3i+1] = Fz_i, q[3i+2] = L0_i (cables numbered from 0 here,
// from 1 in everything a user sees).
// Residuals f (2n + 6):
//   f[2i]   = x_b,i - d_i,  f[2i+1] = z_b,i - h_i            (metres)
//   f[2n..2n+2] = (sum_i F_i + f_ext) / (m g)                 (forces, in platform weights)
//   f[2n+3..2n+5] = (sum_i r_i x F_i + m_ext) / (m g)         (moments about C, in metres)
// with F_i = -(Fx_i u_ix, Fx_i u_iy, Fz_i). The scaling by the weight m g makes every residual
// O(1) for the solvers' norms; it does not change the zero set.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "catena/interval/scalar.hpp"
#include "catena/robots/cable.hpp"
#include "catena/robots/robot.hpp"

namespace catena {

template <class T>
struct CableGeometry {
  T d, h, ux, uy;
};

// A leading constraint of a border point: which cable is at which limit.
enum class LimitKind {
  tension_b,  // H_j = Fx^2 + Fz^2 = T^2 (the paper's)
  tension_a,  // Fx^2 + (Fz - w L0)^2 = T^2 (the exact largest tension)
  length,     // L0_j = L_max
  altitude,   // world altitude of the lowest point of cable j = h_min
};

struct Limit {
  LimitKind kind = LimitKind::tension_b;
  int cable = 0;       // 0-based
  double value = 0.0;  // T [N], L_max [m] or h_min [m]
};

class CdprModel {
 public:
  struct CableData {
    bool ideal = false;
    double EA0 = 0.0, w = 0.0;
  };

  CdprModel() = default;
  // At the robot's default slice orientation, or at the given roll, pitch, yaw [rad].
  explicit CdprModel(const Robot& robot) : CdprModel(robot, robot.slice.rpy) {}
  CdprModel(const Robot& robot, const Eigen::Vector3d& rpy);

  int n() const { return int(A.size()); }
  double weight() const { return mass * g; }

  template <class T>
  CableGeometry<T> geometry(int i, const T& x, const T& y, const T& z) const {
    using std::sqrt;
    const T dx = x + (r[i].x() - A[i].x());
    const T dy = y + (r[i].y() - A[i].y());
    const T h = z + (r[i].z() - A[i].z());
    const T d = sqrt(sqr(dx) + sqr(dy));
    return {d, h, dx / d, dy / d};
  }

  template <class T>
  CableEnd<T> cable_end(int i, const T& Fx, const T& Fz, const T& L0) const {
    if (cable[i].ideal) return ideal_end(Fx, Fz, L0);
    return irvine_end(Fx, Fz, L0, cable[i].EA0, cable[i].w);
  }

  // Lowest point of cable i relative to A_i.
  template <class T>
  T lowest_altitude(int i, const T& Fx, const T& Fz, const T& L0) const {
    if (cable[i].ideal) return ideal_lowest_altitude(Fx, Fz, L0);
    return catena::lowest_altitude(Fx, Fz, L0, cable[i].EA0, cable[i].w);
  }

  // What cable i contributes to the IK residuals: its two catenary residuals, then its share of
  // the six equilibrium rows before the division by m g (force, moment about C). The equilibrium
  // rows are (external wrench + the sum of these shares) / (m g) and nothing else: the structured
  // Hessian bounds of robots/hessian_bound.hpp rest on that.
  template <class T>
  void cable_terms(int i, const T& Fx, const T& Fz, const T& L0, const T& x, const T& y, const T& z,
                   T* t) const {
    const CableGeometry<T> gm = geometry(i, x, y, z);
    const CableEnd<T> e = cable_end(i, Fx, Fz, L0);
    t[0] = e.x - gm.d;
    t[1] = e.z - gm.h;
    // The cable pulls the platform with F_i = -(Fx u_x, Fx u_y, Fz), at r_i from C.
    const T Fi[3] = {-(Fx * gm.ux), -(Fx * gm.uy), -Fz};
    const Eigen::Vector3d& ri = r[i];
    for (int k = 0; k < 3; ++k) t[2 + k] = Fi[k];
    t[5] = ri.y() * Fi[2] - ri.z() * Fi[1];
    t[6] = ri.z() * Fi[0] - ri.x() * Fi[2];
    t[7] = ri.x() * Fi[1] - ri.y() * Fi[0];
  }

  // The 2n + 6 IK residuals (layout above). q and f point to 3n and 2n + 6 scalars.
  template <class T>
  void ik_residuals(const T* q, const T& x, const T& y, const T& z, T* f) const {
    const int nc = n();
    const double s = 1.0 / weight();
    T wrench[6] = {T(f_ext.x()), T(f_ext.y()), T(f_ext.z()), T(m_ext.x()), T(m_ext.y()), T(m_ext.z())};
    for (int i = 0; i < nc; ++i) {
      T t[8];
      cable_terms(i, q[3 * i], q[3 * i + 1], q[3 * i + 2], x, y, z, t);
      f[2 * i] = t[0];
      f[2 * i + 1] = t[1];
      for (int k = 0; k < 6; ++k) wrench[k] = wrench[k] + t[2 + k];
    }
    for (int k = 0; k < 6; ++k) f[2 * nc + k] = wrench[k] * s;
  }

  // One leading constraint, scaled to O(1):
  //   tension_b: H_j/T^2 - 1,  tension_a: T_A^2/T^2 - 1,  length: L0_j/L_max - 1,
  //   altitude: A_jz + lowest_j - h_min (metres, like the cable residuals).
  template <class T>
  T limit_residual(const Limit& lim, const T* q) const {
    const int j = lim.cable;
    const T& Fx = q[3 * j];
    const T& Fz = q[3 * j + 1];
    const T& L0 = q[3 * j + 2];
    switch (lim.kind) {
      case LimitKind::tension_b:
        return tension_b_sq(Fx, Fz) * (1.0 / sqr(lim.value)) - 1.0;
      case LimitKind::tension_a:
        return tension_a_sq(Fx, Fz, L0, cable[j].w) * (1.0 / sqr(lim.value)) - 1.0;
      case LimitKind::length:
        return L0 * (1.0 / lim.value) - 1.0;
      case LimitKind::altitude:
        return lowest_altitude(j, Fx, Fz, L0) + (A[j].z() - lim.value);
    }
    return T(0.0);
  }

  std::string name;
  std::vector<Eigen::Vector3d> A, b, r;  // r_i = R b_i
  std::vector<CableData> cable;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double mass = 0.0, g = 9.81;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_ext = Eigen::Vector3d::Zero();  // external force at C (gravity)
  Eigen::Vector3d m_ext = Eigen::Vector3d::Zero();  // external moment about C ((R com) x f)
};

}  // namespace catena

// Compiled once for the common scalars (the instantiation catalogue).
#include "catena/robots/model.txx"
