// verify/ for stationary pieces of an 8-cable border (COGIRO calibrated, z = 2 m): where the
// min-max tension over the IK variety is reached with only two cables at T, the border is a curve
// of KktFamily<8, 2> (robots/kkt_systems.hpp), and a vertex carries q, the IK multipliers mu and
// lambda_2. The piece is built here: T is the margin at (-4.51, 2.27) (cables 3 and 4 active,
// multipliers 0.15 / 0.85: the pose), the vertices are Newton points of the family with y
// fixed at 2.27, 2.275, 2.28. Verify re-proves vertices, pieces and the border item (lambda > 0
// over every tube); tampered copies are refused.
//
// Event ends, from a tracer report (data/cogiro_stationary_piece70.json, cut from a certified
// calibrated trace, z = 2 m, T = 470 N): stationary piece 70 (cable 2 alone at T) between the
// piece with cables 1 and 2 (vertex 0: cable 1 at T) and the one with cables 2 and 3 (vertex 8:
// cable 3 at T). There the side condition H_j < T^2 of the third cable cannot hold strictly: the
// end vertices are proven on KktEvent<8, 1> with H_j = T^2, and the end pieces prove H_j < T^2
// up to them by monotonicity.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "catena/report/report.hpp"
#include "catena/robots/kkt_systems.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/verify/verify.hpp"
#include "stated_bounds.hpp"

namespace {

using namespace catena;
using namespace catena::verify;
using workspace::Report;
using workspace::BorderRole;
using workspace::CableModel;
using workspace::ConstraintKind;
using workspace::StopKind;

const Robot& calibrated() {
  static const Robot r = load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/cogiro-calibrated.json");
  return r;
}

using F = KktFamily<8, 2>;

struct Piece {
  Report report;
  double T = 0.0;
  std::vector<int> active;
};

// The report with one stationary arc of three vertices (built once: Ipopt and Newton).
const Piece& piece() {
  static const Piece p = [] {
    Piece out;
    const CdprModel m(calibrated());
    TensionMarginOptions o;
    o.active_tolerance = 1e-5;
    const TensionMargin tm = tension_margin(m, Eigen::Vector3d(-4.51, 2.27, 2.0), o);
    EXPECT_TRUE(tm.ok) << tm.status;
    EXPECT_EQ(tm.active.size(), 2u);
    out.T = tm.margin;
    out.active = tm.active;
    F fam;
    fam.model = &m;
    fam.z = 2.0;
    fam.scale = tm.margin;
    for (int j = 0; j < 2; ++j) {
      fam.limits[j] = {LimitKind::tension_b, tm.active[j], tm.margin};
      fam.sign[j] = 1.0;
    }
    Report& r = out.report;
    r.robot = calibrated().name;
    r.cables = 8;
    r.slice.z = 2.0;
    r.slice.T = tm.margin;
    for (const auto& A : m.A) r.anchors.push_back({A.x(), A.y(), A.z()});
    workspace::Arc a;
    a.id = 0;
    a.kind = ConstraintKind::tension;
    a.border = BorderRole::outer;
    for (int c : tm.active) a.leading.push_back({ConstraintKind::tension, c + 1});
    std::array<double, F::N> u = kkt_start(fam, tm.q.data(), -4.51, 2.27);
    for (double y : {2.27, 2.275, 2.28}) {
      KktFixed<8, 2> sys{fam, 1, y};
      u[F::Y] = y;
      auto w = sys.reduce(u);
      NewtonOptions no;
      no.max_iterations = 30;
      const NewtonResult nr = newton(sys, w, no);
      EXPECT_TRUE(nr.converged) << "y = " << y;
      u = sys.expand(w);
      workspace::Vertex v;
      v.x = u[F::X];
      v.y = u[F::Y];
      v.q.assign(u.begin(), u.begin() + F::Q);
      v.q.insert(v.q.end(), u.begin() + F::MU, u.end());
      a.vertices.push_back(v);
    }
    state_pieces(a);
    r.arcs.push_back(a);
    return out;
  }();
  return p;
}

std::set<std::string> refused(const VerificationResult& v) {
  std::set<std::string> s;
  for (const auto& it : v.items)
    if (!it.certified) s.insert(std::string(to_string(it.kind)) + " " + std::to_string(it.index));
  return s;
}

const ItemResult& find(const VerificationResult& v, const std::string& kind, int index) {
  for (const auto& it : v.items)
    if (to_string(it.kind) == kind && it.index == index) return it;
  throw std::runtime_error("no item " + kind);
}

TEST(VerifyStationary, APieceWithTwoCablesAtTIsCertified) {
  const Piece& p = piece();
  ASSERT_EQ(p.report.arcs[0].vertices.size(), 3u);
  ASSERT_EQ(p.report.arcs[0].vertices[0].q.size(), std::size_t(24 + 22 + 1));
  const VerificationResult v = verify_report(p.report);
  for (const auto& it : v.items) EXPECT_TRUE(it.certified) << it.kind << " " << it.index << ": " << it.reason;
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 3);
  EXPECT_EQ(v.by_kind.at(ItemKind::piece).first, 2);
  EXPECT_EQ(v.by_kind.at(ItemKind::arc).first, 1);
  ASSERT_EQ(v.by_kind.count(ItemKind::border), 1u);
  const ItemResult& b = find(v, "border", 0);
  EXPECT_TRUE(b.certified) << b.reason;
  EXPECT_NE(b.note.find("second-order condition not proven"), std::string::npos) << b.note;
}

TEST(VerifyStationary, VerticesAt113Bits) {
  VerifyOptions o;
  o.precision = 113;
  o.pieces = false;
  const VerificationResult v = verify_report(piece().report, o);
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 3);
  EXPECT_FALSE(find(v, "border", 0).certified);  // needs the pieces' tubes
}

TEST(VerifyStationary, TamperedCopiesAreRefused) {
  const Piece& p = piece();
  {  // a vertex moved by a micrometre
    Report r = p.report;
    r.arcs[0].vertices[1].x += 1e-6;
    const VerificationResult v = verify_report(r);
    EXPECT_EQ(refused(v), (std::set<std::string>{"vertex 1", "piece 0", "piece 1", "arc 0", "border 0"}));
  }
  {  // lambda_2 with its sign flipped
    Report r = p.report;
    double& lam = r.arcs[0].vertices[2].q.back();
    ASSERT_GT(lam, 0.01);
    lam = -lam;
    const VerificationResult v = verify_report(r);
    EXPECT_FALSE(find(v, "vertex", 2).certified);
    EXPECT_TRUE(find(v, "vertex", 1).certified);
    EXPECT_FALSE(find(v, "border", 0).certified);
  }
  {  // a wrong active cable
    Report r = p.report;
    int other = 1;
    while (other == p.active[0] + 1 || other == p.active[1] + 1) ++other;
    r.arcs[0].leading[1].cable = other;
    const VerificationResult v = verify_report(r);
    for (int k = 0; k < 3; ++k) EXPECT_FALSE(find(v, "vertex", k).certified) << k;
  }
  {  // the vertex without its multipliers
    Report r = p.report;
    r.arcs[0].vertices[0].q.resize(24);
    const VerificationResult v = verify_report(r);
    EXPECT_NE(find(v, "vertex", 0).reason.find("needs q, mu and lambda"), std::string::npos);
  }
}

Report piece70() {
  std::ifstream in(std::string(CATENA_SOURCE_DIR) + "/tests/verify/data/cogiro_stationary_piece70.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return workspace::report_from_json_text(ss.str());
}

TEST(VerifyStationary, EventEndsOfAPieceAreCertified) {
  const Report r = piece70();
  ASSERT_EQ(r.arcs.size(), 1u);
  ASSERT_EQ(r.arcs[0].leading.size(), 1u);
  ASSERT_EQ(r.arcs[0].vertices.size(), 9u);
  const VerificationResult v = verify_report(r);
  for (const auto& it : v.items) EXPECT_TRUE(it.certified) << it.kind << " " << it.index << ": " << it.reason;
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 9);
  EXPECT_EQ(v.by_kind.at(ItemKind::piece).first, 8);
  EXPECT_EQ(v.by_kind.at(ItemKind::border).first, 1);
  // The ends are events: one more cable at T, as the equation of the event system.
  EXPECT_NE(find(v, "vertex", 0).note.find("H_1 < T^2 at its bound"), std::string::npos) << find(v, "vertex", 0).note;
  EXPECT_NE(find(v, "vertex", 8).note.find("H_3 < T^2 at its bound"), std::string::npos) << find(v, "vertex", 8).note;
  for (int k = 1; k < 8; ++k) EXPECT_EQ(find(v, "vertex", k).note, "") << k;
}

TEST(VerifyStationary, TamperedEventEndsAreRefused) {
  // Point items only (a refused vertex refuses its pieces by the link, tested above).
  const Report base = piece70();
  VerifyOptions o;
  o.pieces = false;
  {  // the end vertex 10 micrometres off the event
    Report r = base;
    r.arcs[0].vertices[8].y += 1e-5;
    const VerificationResult v = verify_report(r, o);
    EXPECT_FALSE(find(v, "vertex", 8).certified);
    for (int k = 0; k < 8; ++k) EXPECT_TRUE(find(v, "vertex", k).certified) << k;
  }
  {  // Fx_3 at the end off in its 6th digit: the event's numbers no longer solve its system
    Report r = base;
    r.arcs[0].vertices[8].q[3 * 2] *= 1.0 + 1e-5;  // Fx_3
    const VerificationResult v = verify_report(r, o);
    EXPECT_FALSE(find(v, "vertex", 8).certified);
    EXPECT_TRUE(find(v, "vertex", 7).certified);
    EXPECT_TRUE(find(v, "vertex", 0).certified);
  }
  {  // a wrong cable at T: no vertex, end or not, is proven
    Report r = base;
    r.arcs[0].leading[0].cable = 3;  // cable 3 alone at T: every vertex off its system
    const VerificationResult v = verify_report(r, o);
    for (int k = 0; k < 9; ++k) EXPECT_FALSE(find(v, "vertex", k).certified) << k;
  }
}

}  // namespace
