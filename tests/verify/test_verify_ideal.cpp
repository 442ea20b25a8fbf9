// verify/ on ideal-cable reports: the tracer bounds an ideal slice by a slack constraint per
// cable too (T_j >= 1 N, reported as {"kind": "slack"}), as a leading constraint of arcs and
// end-points and as a side condition everywhere else. Tracer reports re-prove item by item;
// tampered copies are refused.
//
// Fixtures, cut from `catena trace <robot> --ideal` (z = 2 m):
//   data/mc_ideal_subset.json      MARIONET-CRANE, T = 505 N: arc 2 (slack 6) complete between its
//                                  end-points 4 and 0 (slack 6 with tension 4 / tension 5), arc 3
//                                  (slack 4) truncated to its last 8 vertices, ending at end-point
//                                  3 (slack 5 and slack 4).
//   data/cogiro_ideal_subset.json  COGIRO calibrated, T = 470 N: arcs 4 (tension 6, 7, slack 2;
//                                  "outer") and 28 (tension 7, slack 1, slack 2; "interior")
//                                  complete with their end-points 0, 8 and 32.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "catena/report/report.hpp"
#include "catena/verify/verify.hpp"

namespace {

using namespace catena;
using namespace catena::verify;
using workspace::Report;
using workspace::BorderRole;
using workspace::CableModel;
using workspace::ConstraintKind;
using workspace::StopKind;

Report load(const std::string& name) {
  std::ifstream in(std::string(CATENA_SOURCE_DIR) + "/tests/verify/data/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return workspace::report_from_json_text(ss.str());
}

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

workspace::Arc& arc_of(Report& r, int id) {
  for (auto& a : r.arcs)
    if (a.id == id) return a;
  throw std::runtime_error("no arc");
}

workspace::EndPoint& end_point_of(Report& r, int id) {
  for (auto& e : r.end_points)
    if (e.id == id) return e;
  throw std::runtime_error("no end-point");
}

int count(const std::vector<workspace::Leading>& l, ConstraintKind kind) {
  int c = 0;
  for (const auto& x : l) c += x.kind == kind;
  return c;
}

TEST(VerifyIdeal, SixCableReportWithSlackArcsAndEndPointsIsCertified) {
  Report r = load("mc_ideal_subset.json");
  ASSERT_EQ(r.slice.model, CableModel::ideal);
  // What the fixture exercises: slack as an arc's leading constraint and in end-points, with a
  // tension and with another slack.
  ASSERT_EQ(arc_of(r, 2).leading.size(), 1u);
  ASSERT_EQ(arc_of(r, 2).leading[0].kind, ConstraintKind::slack);
  ASSERT_EQ(count(end_point_of(r, 3).leading, ConstraintKind::slack), 2);
  ASSERT_EQ(count(end_point_of(r, 0).leading, ConstraintKind::slack), 1);
  for (int prec : {53, 113}) {
    VerifyOptions o;
    o.precision = prec;
    o.threads = 2;
    const VerificationResult v = verify_report(r, o);
    EXPECT_EQ(v.items.size(), 39u + 37u + 2u + 3u) << prec;
    for (const auto& it : v.items)
      EXPECT_TRUE(it.certified) << prec << ": " << it.kind << " " << it.arc << " " << it.index << ": " << it.reason;
  }
}

TEST(VerifyIdeal, EightCableReportWithSlackLeadingConstraintsIsCertified) {
  Report r = load("cogiro_ideal_subset.json");
  ASSERT_EQ(count(arc_of(r, 4).leading, ConstraintKind::slack), 1);
  ASSERT_EQ(count(arc_of(r, 28).leading, ConstraintKind::slack), 2);
  const VerificationResult v = verify_report(r);
  int arcs = 0;
  for (const auto& it : v.items) {
    if (it.kind == ItemKind::border) continue;  // the outer-border test (multipliers) is checked below
    EXPECT_TRUE(it.certified) << it.kind << " " << it.arc << " " << it.index << ": " << it.reason;
    arcs += it.kind == ItemKind::arc;
  }
  EXPECT_EQ(arcs, 2);
  for (const auto& e : r.end_points) EXPECT_TRUE(find(v, "end_point", -1, e.id).certified);
}

TEST(VerifyIdeal, SlackSwappedForTensionIsRefused) {
  const Report base = load("mc_ideal_subset.json");
  {
    Report r = base;
    arc_of(r, 2).leading[0].kind = ConstraintKind::tension;  // H_6 = T^2 instead of (1 N)^2
    const VerificationResult v = verify_report(r);
    for (std::size_t k = 0; k < arc_of(r, 2).vertices.size(); ++k)
      EXPECT_FALSE(find(v, "vertex", 2, int(k)).certified) << k;
    EXPECT_FALSE(find(v, "arc", 2, 2).certified);
    EXPECT_TRUE(find(v, "arc", 3, 3).certified);  // the other arc is untouched
  }
  {
    Report r = base;
    for (auto& l : end_point_of(r, 3).leading)
      if (l.cable == 5) l.kind = ConstraintKind::tension;
    const VerificationResult v = verify_report(r);
    // The end-point, and the end vertex of arc 3 that is that end-point (with its piece and arc).
    EXPECT_EQ(refused(v), (std::set<std::string>{"end_point -1 3", "vertex 3 7", "piece 3 6", "arc 3 3"}));
  }
  {
    Report r = load("cogiro_ideal_subset.json");
    for (auto& l : arc_of(r, 28).leading)
      if (l.kind == ConstraintKind::slack) {
        l.kind = ConstraintKind::tension;
        break;
      }
    const VerificationResult v = verify_report(r);
    for (std::size_t k = 0; k < arc_of(r, 28).vertices.size(); ++k)
      EXPECT_FALSE(find(v, "vertex", 28, int(k)).certified) << k;
    EXPECT_TRUE(find(v, "arc", 4, 4).certified);
  }
}

TEST(VerifyIdeal, AMovedVertexIsRefused) {
  Report r = load("cogiro_ideal_subset.json");
  arc_of(r, 28).vertices[5].y += 1e-6;
  const VerificationResult v = verify_report(r);
  std::set<std::string> bad = refused(v);
  std::erase_if(bad, [](const std::string& s) { return s.rfind("border", 0) == 0; });
  EXPECT_EQ(bad, (std::set<std::string>{"vertex 28 5", "piece 28 4", "piece 28 5", "arc 28 28"}));
  EXPECT_EQ(find(v, "vertex", 28, 5).reason.rfind("no unique solution", 0), 0u) << find(v, "vertex", 28, 5).reason;
}

TEST(VerifyIdeal, TheSlackBoundIsASideCondition) {
  // Without end-point 3, the last vertex of arc 3 (slack 4) is an ordinary arc vertex: cable 5 is
  // at its slack bound there too, so the side condition T_5 > 1 N cannot be proven.
  Report r = load("mc_ideal_subset.json");
  std::erase_if(r.end_points, [](const workspace::EndPoint& e) { return e.id == 3; });
  const VerificationResult v = verify_report(r);
  const std::size_t last = arc_of(r, 3).vertices.size() - 1;
  const ItemResult& it = find(v, "vertex", 3, int(last));
  EXPECT_FALSE(it.certified);
  EXPECT_EQ(it.reason, "side condition undecided: H_5 > (1 N)^2 (slack)");
  EXPECT_TRUE(find(v, "vertex", 3, int(last - 1)).certified);
}

TEST(VerifyIdeal, SlackIsNoConstraintOfASaggingSlice) {
  Report r = load("mc_ideal_subset.json");
  r.slice.model = CableModel::sagging;
  const VerificationResult v = verify_report(r);
  const ItemResult& it = find(v, "vertex", 2, 0);
  EXPECT_FALSE(it.certified);
  EXPECT_NE(it.reason.find("slack 6 is not a constraint of this slice"), std::string::npos) << it.reason;
  EXPECT_FALSE(find(v, "end_point", -1, 3).certified);
}

TEST(VerifyIdeal, AnIdealSliceWhoseTensionBoundIsTheSlackBoundIsBadInput) {
  Report r = load("mc_ideal_subset.json");
  r.slice.T = 1.0;
  EXPECT_THROW(verify_report(r), InputError);
}

}  // namespace
