// verify/: a report written by the tracer re-proves item by item; tampered reports are refused
// exactly where they were touched; bad input is rejected.
//
// Fixture: data/mc_z2_subset.json, cut from `catena trace marionet-crane` (z = 2 m, T = 505 N,
// certified): arc 3 complete between end-points 1 and 3, arcs 0 and 2 truncated, all 4 end-points.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <fstream>
#include <set>
#include <sstream>

#include "catena/interval/interval.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/verify/compare.hpp"
#include "catena/verify/families.hpp"
#include "catena/verify/json.hpp"
#include "catena/verify/verify.hpp"

namespace {

using namespace catena;
using namespace catena::verify;
using workspace::Report;
using workspace::BorderRole;
using workspace::CableModel;
using workspace::ConstraintKind;
using workspace::StopKind;

Report fixture() {
  std::ifstream in(std::string(CATENA_SOURCE_DIR) + "/tests/verify/data/mc_z2_subset.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return workspace::report_from_json_text(ss.str());
}

VerificationResult run(const Report& r, VerifyOptions o = {}) { return verify_report(r, o); }

// The items that are not certified, as "kind arc index".
std::set<std::string> refused(const VerificationResult& v) {
  std::set<std::string> s;
  for (const auto& it : v.items)
    if (!it.certified) s.insert(std::string(to_string(it.kind)) + " " + std::to_string(it.arc) + " " + std::to_string(it.index));
  return s;
}

const ItemResult& find(const VerificationResult& v, const std::string& kind, int arc, int index) {
  for (const auto& it : v.items)
    if (to_string(it.kind) == kind && it.arc == arc && it.index == index) return it;
  throw std::runtime_error("no item " + kind);
}

std::size_t arc_index(const Report& r, int id) {
  for (std::size_t a = 0; a < r.arcs.size(); ++a)
    if (r.arcs[a].id == id) return a;
  throw std::runtime_error("no arc");
}

TEST(Verify, EveryItemOfTheTracersReportIsCertifiedInDouble) {
  const Report r = fixture();
  const VerificationResult v = run(r);
  for (const auto& it : v.items) {
    EXPECT_TRUE(it.certified) << it.kind << " " << it.arc << " " << it.index << ": " << it.reason;
  }
  int vertices = 0;
  for (const auto& a : r.arcs) vertices += int(a.vertices.size());
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, vertices);
  EXPECT_EQ(v.by_kind.at(ItemKind::piece).first, vertices - int(r.arcs.size()));
  EXPECT_EQ(v.by_kind.at(ItemKind::end_point).first, int(r.end_points.size()));
  EXPECT_EQ(v.by_kind.at(ItemKind::arc).first, int(r.arcs.size()));
  // The tracer's Newton points are accurate: the certified distance to the true solution is
  // far below the box (1e-9 relative), and the polygon follows the border to within millimetres.
  for (const auto& it : v.items) {
    if (it.kind == ItemKind::vertex) {
      EXPECT_LT(it.radius, 1e-10);
    }
    if (it.kind == ItemKind::arc) {
      EXPECT_GT(it.hausdorff, 0.0);
      EXPECT_LT(it.hausdorff, 1e-2);
    }
  }
}

TEST(Verify, SameStatusAt113Bits) {
  Report r = fixture();
  r.arcs.resize(1);  // arc 0 (40 vertices) and the end-points: MPFR is slow
  r.arcs[0].vertices.resize(12);
  const VerificationResult d = run(r);
  VerifyOptions o;
  o.precision = 113;
  const VerificationResult m = run(r, o);
  ASSERT_EQ(d.items.size(), m.items.size());
  for (std::size_t i = 0; i < d.items.size(); ++i) {
    EXPECT_EQ(d.items[i].certified, m.items[i].certified) << d.items[i].kind << " " << d.items[i].index;
    EXPECT_TRUE(m.items[i].certified) << m.items[i].reason;
  }
}

TEST(Verify, ResultsDoNotDependOnTheThreadCount) {
  const Report r = fixture();
  VerifyOptions o;
  o.threads = 1;
  const std::string one = to_json(run(r, o)).dump();
  o.threads = 2;
  EXPECT_EQ(one, to_json(run(r, o)).dump());
}

// The Hausdorff bound of each piece against an independent computation: the true border at the
// middle of the piece's parameter range (Newton on BorderSystem<6,1>) is within the bound of the
// drawn segment, and the bound is not wildly pessimistic.
TEST(Verify, PieceBoundsHoldTheTrueBorderAtTheMiddle) {
  const Report r = fixture();
  const VerificationResult v = run(r);
  const Robot robot = robot_for_report(r, {});
  const CdprModel m = model_for_report(r, robot);
  const auto& arc = r.arcs[arc_index(r, 3)];
  const Limit lim{LimitKind::tension_b, arc.leading[0].cable - 1, r.slice.T};
  double worst_ratio = 0.0;
  for (std::size_t k = 0; k + 1 < arc.vertices.size(); ++k) {
    const auto& a = arc.vertices[k];
    const auto& b = arc.vertices[k + 1];
    const bool along_x = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
    const double sx = 0.5 * (a.x + b.x), sy = 0.5 * (a.y + b.y);
    // Fix the parameter coordinate at the middle, solve for the other.
    const BorderSystem<6, 1> sys(m, {lim}, Eigen::Vector3d(sx, sy, r.slice.z), along_x ? 1 : 0);
    std::array<double, 19> u;
    for (int j = 0; j < 18; ++j) u[j] = 0.5 * (a.q[j] + b.q[j]);
    u[18] = along_x ? sy : sx;
    ASSERT_TRUE(newton(sys, u).converged);
    const double deviation = std::fabs(u[18] - (along_x ? sy : sx));
    const double bound = find(v, "piece", 3, int(k)).hausdorff;
    EXPECT_LE(deviation, bound) << "piece " << k;
    worst_ratio = std::max(worst_ratio, bound / (deviation + 1e-7));
  }
  // Measured: the bound is pessimistic where the border is nearly straight (true deviation
  // ~1e-7 m, bound ~2e-4 m: the interval enclosure of the second derivative over the tube).
  EXPECT_LT(worst_ratio, 1e4);
}

// ---- tampering ---------------------------------------------------------------------------
// Touching vertex k of an arc refuses vertex k and the pieces k-1 and k (and so the arc); every
// other item stays certified.
std::set<std::string> touched(int arc, int k, int last) {
  std::set<std::string> s = {"vertex " + std::to_string(arc) + " " + std::to_string(k),
                             "arc " + std::to_string(arc) + " " + std::to_string(arc)};
  if (k > 0) s.insert("piece " + std::to_string(arc) + " " + std::to_string(k - 1));
  if (k < last) s.insert("piece " + std::to_string(arc) + " " + std::to_string(k));
  return s;
}

TEST(Verify, MovingOneVertexByAMicrometreIsRefused) {
  Report r = fixture();
  const std::size_t a = arc_index(r, 3);
  const int k = 13;
  auto& V = r.arcs[a].vertices;
  // Perpendicular to the arc.
  const double tx = V[k + 1].x - V[k - 1].x, ty = V[k + 1].y - V[k - 1].y, n = std::hypot(tx, ty);
  V[k].x += -ty / n * 1e-6;
  V[k].y += tx / n * 1e-6;
  const VerificationResult v = run(r);
  EXPECT_EQ(refused(v), touched(3, k, int(V.size()) - 1));
  EXPECT_NE(find(v, "vertex", 3, k).reason.find("no unique solution"), std::string::npos);
}

TEST(Verify, MovingOneVertexAlongX) {
  Report r = fixture();
  const std::size_t a = arc_index(r, 0);
  r.arcs[a].vertices[20].x += 1e-6;
  EXPECT_EQ(refused(run(r)), touched(0, 20, 39));
}

TEST(Verify, ChangingOneIkUnknownInItsSixthDigitIsRefused) {
  Report r = fixture();
  const std::size_t a = arc_index(r, 3);
  double& q = r.arcs[a].vertices[5].q[7];  // Fz of cable 3
  const double e = std::pow(10.0, std::floor(std::log10(std::fabs(q))) - 5);  // 6th significant digit
  q += e;
  EXPECT_EQ(refused(run(r)), touched(3, 5, int(r.arcs[a].vertices.size()) - 1));
}

TEST(Verify, SwappingTheLeadingCableRefusesTheWholeArcOnly) {
  Report r = fixture();
  const std::size_t a = arc_index(r, 3);
  r.arcs[a].leading[0].cable = 4;  // was 3
  const VerificationResult v = run(r);
  std::set<std::string> expect;
  const int nv = int(r.arcs[a].vertices.size());
  for (int k = 0; k < nv; ++k) expect.insert("vertex 3 " + std::to_string(k));
  for (int k = 0; k + 1 < nv; ++k) expect.insert("piece 3 " + std::to_string(k));
  expect.insert("arc 3 3");
  EXPECT_EQ(refused(v), expect);
}

// Deleting a vertex falsifies nothing: the remaining polygon still follows the true border, so
// every vertex and the longer piece still certify. What changes is the piece's Hausdorff bound;
// with a limit between the old and the new bound, exactly the merged piece (and its arc) is refused.
// A deleted vertex: the merged piece is proven, with a larger bound than either piece it replaces.
// The statement of its first vertex was made for the shorter piece, so it is refused; in a report
// that states nothing (not certified), only --max-hausdorff can tell.
TEST(Verify, DeletingAVertexWidensThePieceBound) {
  Report r = fixture();
  const std::size_t a = arc_index(r, 3);
  const int k = 13;
  const VerificationResult before = run(r);
  const double h_old = std::max(find(before, "piece", 3, k - 1).hausdorff, find(before, "piece", 3, k).hausdorff);
  r.arcs[a].vertices.erase(r.arcs[a].vertices.begin() + k);
  const VerificationResult after = run(r);
  const ItemResult merged = find(after, "piece", 3, k - 1);
  EXPECT_GT(merged.hausdorff, h_old);
  EXPECT_EQ(merged.reason.rfind("hausdorff: bound ", 0), 0u) << merged.reason;
  EXPECT_EQ(refused(after), (std::set<std::string>{"piece 3 " + std::to_string(k - 1), "arc 3 3"}));
  Report plain = r;
  plain.slice.certified = false;
  for (auto& arc : plain.arcs)
    for (auto& v : arc.vertices) v.hausdorff = 0.0;
  EXPECT_TRUE(run(plain).all_certified());
  VerifyOptions o;
  o.max_hausdorff = 0.5 * (h_old + merged.hausdorff);
  const auto base = refused(run(fixture(), o));
  const auto got = refused(run(plain, o));
  EXPECT_FALSE(base.count("piece 3 " + std::to_string(k - 1)));
  EXPECT_FALSE(base.count("piece 3 " + std::to_string(k)));
  EXPECT_TRUE(got.count("piece 3 " + std::to_string(k - 1)));
}

TEST(Verify, AnEndPointMovedOffIsRefused) {
  Report r = fixture();
  r.end_points[2].y += 1e-6;
  const auto s = refused(run(r));
  EXPECT_EQ(s, (std::set<std::string>{"end_point -1 " + std::to_string(r.end_points[2].id)}));
}

// ---- bad input ---------------------------------------------------------------------------
TEST(Verify, BadInput) {
  Report r = fixture();
  VerifyOptions o;
  o.robot_file = "/nonexistent/robot.json";
  EXPECT_THROW(run(r, o), InputError);
  o = {};
  o.precision = 7;
  EXPECT_THROW(run(r, o), InputError);
  Report moved = r;
  moved.anchors[2][0] += 0.01;
  EXPECT_THROW(run(moved), InputError);
  Report unknown = r;
  unknown.robot = "no-such-robot";
  EXPECT_THROW(run(unknown), InputError);
}

// ---- the verifier's families are the model's systems ------------------------------------
TEST(Verify, ArcFamilyAgreesWithBorderSystem) {
  const Report r = fixture();
  const Robot robot = robot_for_report(r, {});
  const CdprModel m = model_for_report(r, robot);
  const Limit lim{LimitKind::tension_b, 2, 505.0};
  const ArcFamily fam{&m, lim, 2.0};
  const auto& v = r.arcs[arc_index(r, 3)].vertices[4];
  const FixedParameter<ArcFamily> fixed{&fam, ArcFamily::X, v.x};
  const BorderSystem<6, 1> bs(m, {lim}, Eigen::Vector3d(v.x, v.y, 2.0), 1);
  std::array<Interval, 19> u;
  for (int k = 0; k < 18; ++k) u[k] = Interval(v.q[k]) + Interval(-1e-9, 1e-9);
  u[18] = Interval(v.y);
  std::array<Interval, 19> f1, f2;
  fixed(u, f1);
  bs(u, f2);
  for (int i = 0; i < 19; ++i) EXPECT_EQ(f1[i], f2[i]) << i;
}

// ---- fold ends ----------------------------------------------------------------------------
// Fixture: data/mc_t520_fold.json, cut from `catena trace marionet-crane --T 520` (certified):
// the singular curve (the IK fold inside the 520 N workspace) and its two ends, solved on the
// fold with the stopping constraint (H_5, H_4 = T^2) at its bound and listed as end-points with
// leading (singular, tension j). verify proves them on the fold-end system (38 x 38, the
// constraint as an equation); before, the side condition H_j < T^2 was undecided there.
Report fold_fixture() {
  std::ifstream in(std::string(CATENA_SOURCE_DIR) + "/tests/verify/data/mc_t520_fold.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return workspace::report_from_json_text(ss.str());
}

// The fold ends of the fixture: end-points whose leading constraints include "singular".
std::vector<std::size_t> fold_ends(const Report& r) {
  std::vector<std::size_t> out;
  for (std::size_t e = 0; e < r.end_points.size(); ++e)
    for (const auto& l : r.end_points[e].leading)
      if (l.kind == ConstraintKind::singular) out.push_back(e);
  return out;
}

TEST(Verify, FoldEndsAndTheirSingularCurveVerify) {
  const Report r = fold_fixture();
  ASSERT_EQ(r.arcs.size(), 1u);
  ASSERT_EQ(r.arcs[0].kind, ConstraintKind::singular);
  ASSERT_EQ(fold_ends(r).size(), 2u);
  const VerificationResult v = run(r);
  for (const auto& it : v.items) EXPECT_TRUE(it.certified) << it.kind << " " << it.arc << " " << it.index << ": " << it.reason;
  EXPECT_EQ(v.by_kind.at(ItemKind::end_point).first, 2);
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, int(r.arcs[0].vertices.size()));
  // Independently of verify: at each fold end the stopping constraint is at its bound and J_q is
  // singular (its smallest singular value is tiny against its largest).
  const Robot robot = robot_for_report(r, {});
  const CdprModel m = model_for_report(r, robot);
  for (std::size_t e : fold_ends(r)) {
    const auto& E = r.end_points[e];
    int j = -1;
    for (const auto& l : E.leading)
      if (l.kind == ConstraintKind::tension) j = l.cable - 1;
    ASSERT_GE(j, 0);
    const double H = E.q[3 * j] * E.q[3 * j] + E.q[3 * j + 1] * E.q[3 * j + 1];
    EXPECT_NEAR(H / (r.slice.T * r.slice.T), 1.0, 1e-12);
    std::array<double, 18> q;
    std::copy(E.q.begin(), E.q.begin() + 18, q.begin());
    Eigen::Matrix<double, 18, 1> f;
    Eigen::Matrix<double, 18, 18> J;
    evaluate_with_jacobian(BorderSystem<6, 0>(m, {}, Eigen::Vector3d(E.x, E.y, r.slice.z)), q, f, J);
    const auto sv = J.jacobiSvd().singularValues();
    EXPECT_LT(sv(17), 1e-9 * sv(0));
  }
}

TEST(Verify, FoldEndsSameStatusAt113Bits) {
  Report r = fold_fixture();
  r.arcs.clear();  // the two fold ends alone: MPFR is slow
  for (auto& e : r.end_points) e.arcs.clear();
  VerifyOptions o;
  o.precision = 113;
  const VerificationResult d = run(r), m = run(r, o);
  ASSERT_EQ(d.items.size(), 2u);
  ASSERT_EQ(m.items.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(d.items[i].certified) << d.items[i].reason;
    EXPECT_TRUE(m.items[i].certified) << m.items[i].reason;
  }
}

// A fold end moved by 1e-6 m is refused, with the curve's end vertex (which is proven only as
// that fold end), its piece and the curve; the end vertex's q changed in its 6th digit refuses
// that vertex, its piece and the curve but not the fold end; a fold end given the wrong constraint
// is refused with the end vertex; without the fold end listed, the end vertex is undecided
// (H_j = T^2 there), as before this proof existed. The other fold end stays certified throughout.
TEST(Verify, TamperedFoldEndsAreRefused) {
  const Report base = fold_fixture();
  const auto& arc = base.arcs[0];
  const int id = arc.id, last = int(arc.vertices.size()) - 1;
  const std::size_t e0 = fold_ends(base)[0];
  // Which end of the curve this fold end is.
  const bool at_back = std::hypot(base.end_points[e0].x - arc.vertices.back().x,
                                  base.end_points[e0].y - arc.vertices.back().y) < 1e-9;
  const int k = at_back ? last : 0;
  const std::string end_vertex = "vertex " + std::to_string(id) + " " + std::to_string(k);
  const std::string end_piece = "piece " + std::to_string(id) + " " + std::to_string(at_back ? last - 1 : 0);
  const std::string the_arc = "arc " + std::to_string(id) + " " + std::to_string(id);
  const std::string the_end = "end_point -1 " + std::to_string(base.end_points[e0].id);
  {
    // Moved with its vertex: both off the fold end.
    Report r = base;
    r.end_points[e0].x += 1e-6;
    r.arcs[0].vertices[std::size_t(k)].x += 1e-6;
    EXPECT_EQ(refused(run(r)), (std::set<std::string>{the_end, end_vertex, end_piece, the_arc}));
  }
  {
    // Moved alone: refused, and the curve's end vertex, no longer at a listed fold end, is
    // undecided on its bound.
    Report r = base;
    r.end_points[e0].y -= 1e-6;
    const VerificationResult v = run(r);
    EXPECT_EQ(refused(v), (std::set<std::string>{the_end, end_vertex, end_piece, the_arc}));
    EXPECT_NE(find(v, "vertex", id, k).reason.find("side condition undecided"), std::string::npos);
  }
  {
    Report r = base;
    auto& V = r.arcs[0].vertices;
    V[std::size_t(k)].q[2] *= 1.0 + 1e-5;  // L0 of cable 1 in its 6th significant digit
    EXPECT_EQ(refused(run(r)), (std::set<std::string>{end_vertex, end_piece, the_arc}));
  }
  {
    Report r = base;
    for (auto& l : r.end_points[e0].leading)
      if (l.kind == ConstraintKind::tension) l.cable = l.cable % 6 + 1;
    const VerificationResult v = run(r);
    const auto s = refused(v);
    EXPECT_TRUE(s.count("end_point -1 " + std::to_string(r.end_points[e0].id)));
    EXPECT_TRUE(s.count(end_vertex));
    EXPECT_EQ(s.size(), 4u);  // the end-point, the end vertex, its piece, the curve
  }
  {
    Report r = base;
    r.end_points.erase(r.end_points.begin() + long(e0));
    const VerificationResult v = run(r);
    EXPECT_EQ(refused(v), (std::set<std::string>{end_vertex, end_piece, the_arc}));
    EXPECT_NE(find(v, "vertex", id, k).reason.find("side condition undecided"), std::string::npos)
        << find(v, "vertex", id, k).reason;
  }
}

// ---- compare -----------------------------------------------------------------------------
TEST(Compare, AReportAgainstItselfAndAgainstAShiftedCopy) {
  const Report r = fixture();
  const Comparison same = compare_reports(r, r);
  EXPECT_EQ(same.matched.size(), r.arcs.size());
  EXPECT_EQ(same.max_hausdorff, 0.0);
  Report s = r;
  for (auto& v : s.arcs[0].vertices) v.y += 1e-3;  // arc 0 moved by 1 mm
  s.arcs.pop_back();                               // arc 3 missing
  const Comparison c = compare_reports(r, s);
  EXPECT_EQ(c.matched.size(), r.arcs.size() - 1);
  ASSERT_EQ(c.only_a.size(), 1u);
  EXPECT_EQ(c.only_a[0].second, r.arcs.back().id);
  EXPECT_TRUE(c.only_b.empty());
  for (const auto& m : c.matched) {
    if (m.arc_a == r.arcs[0].id) {
      EXPECT_GT(m.hausdorff, 0.2e-3);  // vertical shift of a slanted arc
      EXPECT_LE(m.hausdorff, 1e-3 + 1e-12);
    } else {
      EXPECT_EQ(m.hausdorff, 0.0);
    }
  }
}

}  // namespace
