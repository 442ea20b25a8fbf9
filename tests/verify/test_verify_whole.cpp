// verify proves the report as a whole, not only its items: the border is closed, each region's
// polygon runs along certified pieces with its stated area, the branches are those of the start
// pose. Every tampered copy below kept every item it still has certified (verify accepted each of
// them, exit 0, before the checks of verify/src/whole_*.cpp); each is now refused with its reason.
//
// Fixture: data/mc505.json, `catena trace marionet-crane` (the default slice: z = 2 m,
// T = 505 N, start (2, 8); certified): 4 tension arcs between 4 end-points, one region.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "catena/report/report.hpp"
#include "catena/verify/certificate.hpp"

namespace {

using namespace catena;
using namespace catena::verify;
using workspace::Report;

Report mc505() {
  std::ifstream in(std::string(CATENA_SOURCE_DIR) + "/tests/verify/data/mc505.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return workspace::report_from_json_text(ss.str());
}

VerifyOptions two_threads() {
  VerifyOptions o;
  o.threads = 2;
  return o;
}

// The items of the untampered report, proven once (about 4 s).
const VerificationResult& items() {
  static const VerificationResult v = verify_report(mc505(), two_threads());
  return v;
}

const Robot& robot() {
  static const Robot r = robot_for_report(mc505(), VerifyOptions{});
  return r;
}

// The whole-report checks of a copy, against the items' results of the untampered report: the
// copies below only delete, move or reorder, so every item they keep is the one proven there
// (a reordered arc's pieces are not: its order is what topology refuses).
std::vector<ItemResult> whole(const Report& r) { return verify_whole(r, robot(), items().items, two_threads()); }

// The reasons of the refused whole-report items, one per line.
std::string refusals(const std::vector<ItemResult>& w) {
  std::string s;
  for (const ItemResult& it : w)
    if (!it.certified) s += it.reason + "\n";
  return s;
}

void expect_refused(const std::vector<ItemResult>& w, const std::string& part) {
  const std::string s = refusals(w);
  EXPECT_NE(s.find(part), std::string::npos) << "'" << part << "' not among the refusals:\n" << s;
}

// The reasons of the refused arc items of verify_report, one per line.
std::string stated_refusals(const Report& r, const VerifyOptions& o) {
  std::string s;
  for (const ItemResult& it : verify_report(r, o).items)
    if (it.kind == ItemKind::arc && !it.certified) s += it.reason + "\n";
  return s;
}

std::size_t arc_index(const Report& r, int id) {
  for (std::size_t a = 0; a < r.arcs.size(); ++a)
    if (r.arcs[a].id == id) return a;
  throw std::runtime_error("no arc " + std::to_string(id));
}

TEST(VerifyWhole, TheTracersReportIsCertifiedAsAWhole) {
  const Report r = mc505();
  ASSERT_TRUE(items().all_certified());
  const std::vector<ItemResult> w = whole(r);
  EXPECT_EQ(refusals(w), "");
  int topology = 0, region = 0, regions = 0, branches = 0;
  for (const ItemResult& it : w) {
    topology += it.kind == ItemKind::topology;
    region += it.kind == ItemKind::region;
    regions += it.kind == ItemKind::regions;
    branches += it.kind == ItemKind::branches;
  }
  EXPECT_EQ(topology, int(r.arcs.size() + r.end_points.size()));
  EXPECT_EQ(region, int(r.regions.size()));
  EXPECT_EQ(regions, 1);
  EXPECT_EQ(branches, 1);
  // verify_certificate: the items and the whole, from the robot file alone.
  const VerificationResult v = verify_certificate(r, two_threads());
  EXPECT_TRUE(v.all_certified());
  EXPECT_EQ(v.items.size(), items().items.size() + w.size());
}

// "0 of 0 items certified": arcs and end-points removed, regions and areas kept.
TEST(VerifyWhole, AnEmptyReportIsRefused) {
  Report r = mc505();
  r.arcs.clear();
  r.end_points.clear();
  const VerificationResult v = verify_certificate(r, two_threads());
  EXPECT_FALSE(v.all_certified());
  std::string s;
  for (const ItemResult& it : v.items)
    if (!it.certified) s += it.reason + "\n";
  EXPECT_NE(s.find("region: region 0: edge 0"), std::string::npos) << s;
  EXPECT_NE(s.find("runs along no certified piece of an arc"), std::string::npos) << s;
}

TEST(VerifyWhole, RegionsAreCheckedAgainstTheArcs) {
  const Report base = mc505();
  {  // the polygon scaled 3 times about its first vertex, its area with it
    Report r = base;
    auto& poly = r.regions[0].polygon;
    const auto o = poly[0];
    for (auto& p : poly) p = {o[0] + 3.0 * (p[0] - o[0]), o[1] + 3.0 * (p[1] - o[1])};
    r.regions[0].area *= 9.0;
    r.union_area = r.regions[0].area;
    expect_refused(whole(r), "region: region 0: edge");
  }
  {  // a square of 400 m^2
    Report r = base;
    r.regions[0].polygon = {{-10.0, -10.0}, {10.0, -10.0}, {10.0, 10.0}, {-10.0, 10.0}};
    r.regions[0].holes.clear();
    r.regions[0].area = 400.0;
    r.union_area = 400.0;
    expect_refused(whole(r), "region: region 0: edge 0 from (-10, -10) to (10, -10) runs along no certified piece");
  }
  {  // the right polygon with another area
    Report r = base;
    r.regions[0].area *= 1.001;
    expect_refused(whole(r), "region: region 0: area: the report says");
  }
  {  // no regions at all, the union's area kept
    Report r = base;
    r.regions.clear();
    expect_refused(whole(r), "regions: the report has arcs but no region, and a union_area of 5.786");
  }
  {  // no regions and no area: a report traced with --no-regions claims none
    Report r = base;
    r.regions.clear();
    r.union_area = 0.0;
    EXPECT_EQ(refusals(whole(r)), "");
  }
  {  // a union area the regions do not have
    Report r = base;
    r.union_area *= 2.0;
    expect_refused(whole(r), "regions: union_area");
  }
}

// An open border: one arc deleted with its end-points; a single arc kept.
TEST(VerifyWhole, AnOpenBorderIsRefused) {
  const Report base = mc505();
  {
    Report r = base;
    const workspace::Arc gone = r.arcs[arc_index(r, 3)];
    r.arcs.erase(r.arcs.begin() + long(arc_index(r, 3)));
    std::erase_if(r.end_points, [&](const workspace::EndPoint& e) {
      return std::find(gone.end_points.begin(), gone.end_points.end(), e.id) != gone.end_points.end();
    });
    for (workspace::Arc& a : r.arcs)  // the arcs that met it there no longer name those end-points
      std::erase_if(a.end_points, [&](int id) {
        return std::find(gone.end_points.begin(), gone.end_points.end(), id) != gone.end_points.end();
      });
    const std::vector<ItemResult> w = whole(r);
    expect_refused(w, "topology: arc");
    expect_refused(w, "no end-point of the arc lies at this end");
    expect_refused(w, "region: region 0");
  }
  {  // one arc alone
    Report r = base;
    r.arcs.erase(r.arcs.begin() + 1, r.arcs.end());
    const std::vector<ItemResult> w = whole(r);
    expect_refused(w, "topology: end-point");
    expect_refused(w, "which the report does not have");
  }
}

// Two vertices of an arc swapped, next to each other or far apart: the pieces around them retrace
// each other (items alone only saw a larger Hausdorff bound).
TEST(VerifyWhole, VerticesOutOfOrderAreRefused) {
  const Report base = mc505();
  const std::size_t a = arc_index(base, 1);
  ASSERT_GT(base.arcs[a].vertices.size(), 120u);
  for (const auto& [i, j] : {std::pair<std::size_t, std::size_t>{40, 41}, {30, 110}}) {
    Report r = base;
    std::swap(r.arcs[a].vertices[i], r.arcs[a].vertices[j]);
    expect_refused(whole(r), "topology: arc 1: pieces");
    expect_refused(whole(r), "the vertices are out of order along the curve");
  }
}

// Every item moved to branch 1, with counts.ik_solutions = 2: the start pose has one certified
// IK solution (recomputed).
TEST(VerifyWhole, BranchesThatTheStartPoseDoesNotHaveAreRefused) {
  Report r = mc505();
  for (auto& a : r.arcs) a.branch = 1;
  for (auto& e : r.end_points) e.branch = 1;
  for (auto& g : r.regions) g.branch = 1;
  r.counts["ik_solutions"] = 2;
  const std::vector<ItemResult> w = whole(r);
  expect_refused(w, "branches: the report's counts.ik_solutions is 2, the enumeration finds 1 certified solution(s)");
  r.counts["ik_solutions"] = 1;
  expect_refused(whole(r), "branches: arc 0 is on branch 1, but there are 1 certified IK solution(s) at the start pose");
}

// Each piece of a certified report states a bound on the distance between its segment and the
// true curve; verify proves every piece within its statement. Piece 5 of arc 0 states half of
// what it proves, arc 2 states nothing, and arc 1 lost one vertex in ten (vertices 10, 20, ...):
// each merged piece must be covered by the statement made for the shorter piece it replaces.
TEST(VerifyWhole, EachPiecesStatedHausdorffBoundIsProven) {
  const Report base = mc505();
  for (const workspace::Arc& a : base.arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k)
      ASSERT_GT(a.vertices[k].hausdorff, 0.0) << "arc " << a.id << " piece " << k << " states no bound";
  const auto item = [](const VerificationResult& v, ItemKind kind, int arc, int index) {
    for (const ItemResult& it : v.items)
      if (it.kind == kind && it.arc == arc && it.index == index) return it;
    throw std::runtime_error(std::string("no item ") + to_string(kind));
  };
  for (const workspace::Arc& a : base.arcs)
    for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) {
      const ItemResult it = item(items(), ItemKind::piece, a.id, int(k));
      ASSERT_TRUE(it.certified) << it.reason;
      EXPECT_LE(it.hausdorff, a.vertices[k].hausdorff);
    }
  Report r = base;
  const std::size_t a0 = arc_index(r, 0), a1 = arc_index(r, 1), a2 = arc_index(r, 2);
  r.arcs[a0].vertices[5].hausdorff = item(items(), ItemKind::piece, 0, 5).hausdorff / 2.0;
  for (auto& v : r.arcs[a2].vertices) v.hausdorff = 0.0;
  auto& v1 = r.arcs[a1].vertices;
  std::vector<workspace::Vertex> kept;
  std::vector<int> merged;  // the index in `kept` of each merged piece
  for (std::size_t k = 0; k < v1.size(); ++k) {
    if (k % 10 == 0 && k > 0 && k + 1 < v1.size()) {
      merged.push_back(int(kept.size()) - 1);
      continue;
    }
    kept.push_back(v1[k]);
  }
  v1 = kept;
  const VerificationResult v = verify_report(r, two_threads());
  EXPECT_EQ(item(v, ItemKind::piece, 0, 5).reason.rfind("hausdorff: bound ", 0), 0u) << item(v, ItemKind::piece, 0, 5).reason;
  EXPECT_FALSE(item(v, ItemKind::arc, 0, 0).certified);
  EXPECT_EQ(item(v, ItemKind::piece, 2, 0).reason, "hausdorff: the report states no bound for the piece");
  int refused = 0;
  for (int k : merged) refused += !item(v, ItemKind::piece, 1, k).certified;
  EXPECT_EQ(refused, int(merged.size())) << refused << " of " << merged.size() << " deletions refused";
  EXPECT_FALSE(item(v, ItemKind::arc, 1, 1).certified);
  EXPECT_TRUE(item(v, ItemKind::arc, 3, 3).certified) << item(v, ItemKind::arc, 3, 3).reason;
  // The tracer's own pass states the bounds: a report that states none is not refused for it there.
  VerifyOptions o = two_threads();
  o.state_hausdorff = true;
  Report unstated = base;
  for (workspace::Arc& a : unstated.arcs)
    for (auto& x : a.vertices) x.hausdorff = 0.0;
  EXPECT_EQ(stated_refusals(unstated, o), "");
}

// A region's loops are simple closed curves: polygons that run along the certified pieces but
// retrace them (a spike, a polygon walked twice with twice its area, a hole that is the polygon
// itself with area 0) are refused; before, each edge lay on a piece and the area agreed.
TEST(VerifyWhole, RegionLoopsMustBeSimple) {
  const Report base = mc505();
  ASSERT_GT(base.regions[0].polygon.size(), 20u);
  {  // a spike: back along edge 10 and forward again
    Report r = base;
    auto& poly = r.regions[0].polygon;
    const auto a = poly[10], b = poly[11];
    poly.insert(poly.begin() + 12, {a, b});
    expect_refused(whole(r), "region: region 0: its loop turns back on itself at");
  }
  {  // the polygon walked twice
    Report r = base;
    auto& poly = r.regions[0].polygon;
    const auto once = poly;
    poly.insert(poly.end(), once.begin(), once.end());
    r.regions[0].area *= 2.0;
    r.union_area = r.regions[0].area;
    expect_refused(whole(r), "cross or touch");
  }
  {  // a hole that is the polygon, clockwise: area 0
    Report r = base;
    auto hole = r.regions[0].polygon;
    std::reverse(hole.begin(), hole.end());
    r.regions[0].holes = {hole};
    r.regions[0].area = 0.0;
    r.union_area = 0.0;
    expect_refused(whole(r), " of hole 0 cross or touch");
  }
}

}  // namespace
