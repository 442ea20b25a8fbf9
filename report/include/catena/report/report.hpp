// The result of tracing one slice of the workspace: arcs of the border, their end-points, the
// crossings of arcs on different branches, singular points and curves, and the regions they bound.
// Its JSON form (docs/report.md) is what `catena trace` writes and what verify/ reads back.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "catena/report/names.hpp"

namespace catena::workspace {

// The slice: altitude, orientation, tension threshold, start pose and the optional limits.
struct Slice {
  double z = 0.0;
  std::vector<double> orientation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // R, row-major
  double T = 0.0;
  double start_x = 0.0, start_y = 0.0;
  double L_max = 0.0;      // 0: no limit on the unstrained lengths
  double h = 0.0;          // lowest admissible cable altitude, when has_h
  bool has_h = false;
  CableModel model = CableModel::sagging;
  TensionForm tension = TensionForm::B;
  bool certified = true;           // false for --float: nothing below is proven
  double step = 0.0;               // the fixed step of --float, the initial step otherwise
};

// One constraint at its bound on a border arc.
struct Leading {
  ConstraintKind kind = ConstraintKind::tension;
  int cable = 0;  // 1..n, 0 for singular
};

// A point of an arc with the IK unknowns there (q[3i] = Fx_i, q[3i+1] = Fz_i, q[3i+2] = L0_i,
// then, on a singular curve, the kernel vector v). `certified` is true only when Kantorovich's
// test proved that Newton from the previous vertex converges to a unique solution here.
struct Vertex {
  double x = 0.0, y = 0.0;
  std::vector<double> q;
  bool certified = false;
  double residual = 0.0;  // |f|_inf of the arc's system at (x, y, q)
  // Certified reports: the Hausdorff distance between the segment to the next vertex and the true
  // curve between the two is at most this [m], stated by the tracer from verify's bound and proven
  // again by `catena verify`; 0: not stated (the last vertex, uncertified reports).
  double hausdorff = 0.0;
};

struct Arc {
  int id = 0;
  int branch = 0;  // index of the IK solution at the start pose this arc descends from
  ConstraintKind kind = ConstraintKind::tension;  // kind of the first leading constraint
  std::vector<Leading> leading;  // usually one
  std::vector<Vertex> vertices;
  std::string start;   // how it started: extremal x+ | x- | y+ | y- | end-point N | singular N
  Stop stop_forward, stop_backward;
  bool closed = false;
  std::vector<int> end_points;  // ids of end-points at its two ends (when any)
  // n > 6: outer (on the border of the workspace), interior (both sides inside), mixed, outside.
  BorderRole border = BorderRole::unclassified;
  std::vector<int> cables() const;
};

// A pose with two constraints at their bounds: where two arcs of the same branch meet.
struct EndPoint {
  int id = 0;
  int branch = 0;
  double x = 0.0, y = 0.0;
  std::vector<double> q;
  std::vector<Leading> leading;  // two
  std::vector<int> arcs;         // arcs that end or start here
  bool certified = false;
  bool used_as_start = false;
};

// H_j along one axis direction from a crossing, on one of the two branches (Fig. 3).
struct Probe {
  int arc = 0;
  Direction direction = Direction::x_plus;
  std::vector<double> s;  // distance from the crossing
  std::vector<std::vector<double>> H;  // H[k][j]: H_j / T^2 at s[k]
  ProbeStop stop = ProbeStop::steps;
};

// Where two arcs on different branches cross (the point M of the paper).
struct Crossing {
  int id = 0;
  double x = 0.0, y = 0.0;
  std::vector<int> arcs;                 // two
  std::vector<int> branches;             // their branches
  std::vector<std::vector<double>> q;    // the IK solution of each arc there
  bool solved = false;     // refined with IK + both leading equations (x, y free)
  bool certified = false;  // ... and the refinement proven by Kantorovich
  std::vector<Probe> probes;
};

struct SingularPoint {
  int id = 0;
  int branch = 0;
  double x = 0.0, y = 0.0;
  std::vector<double> q;
  std::string source;   // where it was met
  bool on_curve = false;  // solved on the augmented system (IK + J v = 0)
};

struct Region {
  int id = 0;
  int branch = 0;   // the sheet of IK solutions it lies on (see docs/report.md)
  std::vector<std::array<double, 2>> polygon;  // counter-clockwise
  std::vector<std::vector<std::array<double, 2>>> holes;
  double area = 0.0;            // polygon minus holes, m^2
  std::vector<int> arcs;        // arcs that bound it
};

struct Report {
  std::string robot;
  int cables = 0;
  Slice slice;
  std::vector<std::array<double, 3>> anchors;  // the A_i
  std::vector<Arc> arcs;
  std::vector<EndPoint> end_points;
  std::vector<Crossing> crossings;
  std::vector<SingularPoint> singular_points;
  std::vector<Region> regions;
  double union_area = 0.0;
  std::map<std::string, double> timings;  // seconds per stage
  std::map<std::string, long> counts;
  std::vector<std::string> notes;  // what was approximated, undecided or not done

  // Out of line (report.cpp): the members' copies and destructors are compiled once.
  Report();
  Report(const Report&);
  Report(Report&&) noexcept;
  Report& operator=(const Report&);
  Report& operator=(Report&&) noexcept;
  ~Report();
};

// The report as JSON text (schema "catena-workspace-report/1"). Throws std::runtime_error with a
// one-line message naming the field when the JSON does not follow the schema.
std::string to_json_text(const Report& r);
Report report_from_json_text(const std::string& text);

// One row per vertex: arc,branch,kind,leading,index,x,y,certified.
std::string polylines_csv(const Report& r);

}  // namespace catena::workspace
