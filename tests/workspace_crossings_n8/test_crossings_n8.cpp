// Crossings of the border arcs of COGIRO (n = 8, paper IV-C: "an interior criss-crossed by
// arcs"): workspace/src/redundant_crossings.hpp on a floating-point trace of the calibrated slice
// (z = 2 m, T = 470 N, fixed step 0.25 m, 1.5 s). Each crossing is checked against computations the
// listing does not share: the model's residuals evaluated here, an own enumeration of the
// polyline intersections, and verify/ (Krawczyk, from the robot file), which must prove every
// certified crossing and refuse a moved one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "catena/robots/model.hpp"
#include "catena/robots/robot.hpp"
#include "catena/verify/verify.hpp"
#include "catena/workspace/redundant.hpp"
#include "../../workspace/src/redundant_crossings.hpp"
#include "../../workspace/src/trace_setup.hpp"

namespace {

using namespace catena;
using namespace catena::workspace;
namespace wd = catena::workspace::detail;

constexpr int n = 8, Q = 3 * n;
const std::string kRobots = std::string(CATENA_SOURCE_DIR) + "/robots/";

const Robot& calibrated() {
  static const Robot r = load_robot(kRobots + "cogiro-calibrated.json");
  return r;
}

TraceOptions float_options() {
  const Robot& r = calibrated();
  TraceOptions o;
  o.z = r.slice.z;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  o.certified = false;
  o.step = 0.25;
  o.regions = false;    // the arcs are all the listing needs
  o.crossings = false;  // listed here, on the traced arcs, by the function under test
  return o;
}

const CdprModel& model() {
  static const CdprModel m(wd::traced_robot(calibrated(), float_options()), float_options().rpy);
  return m;
}

wd::RedundantCrossingStats list(Report& rep) {
  wd::RedundantCrossingOptions co;
  co.z = float_options().z;
  return wd::list_redundant_crossings(model(), wd::border_constraints(float_options(), model()), co, rep);
}

struct Listed {
  Report traced;  // as the tracer returned it
  Report rep;     // with the crossings listed
  wd::RedundantCrossingStats st;
};

const Listed& listed() {
  static const Listed l = [] {
    Listed out;
    out.traced = trace_redundant(calibrated(), float_options());
    out.rep = out.traced;
    out.st = list(out.rep);
    return out;
  }();
  return l;
}

const Arc& arc(const Report& rep, int id) {
  for (const Arc& a : rep.arcs)
    if (a.id == id) return a;
  throw std::runtime_error("no arc " + std::to_string(id));
}

double q_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (int k = 0; k < Q; ++k)
    d = std::max(d, std::fabs(a[k] - b[k]) / std::max({std::fabs(a[k]), std::fabs(b[k]), k % 3 == 2 ? 1.0 : 10.0}));
  return d;
}

std::vector<double> lerp(const Vertex& a, const Vertex& b, double t) {
  std::vector<double> q(Q);
  for (int k = 0; k < Q; ++k) q[k] = a.q[k] + t * (b.q[k] - a.q[k]);
  return q;
}

// An own segment test (not workspace/geometry.hpp's), closed segments.
std::optional<std::array<double, 4>> cross(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
  const double rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
  const double den = rx * sy - ry * sx;
  if (den == 0.0) return std::nullopt;
  const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
  const double u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return std::array<double, 4>{t, u, a.x + t * rx, a.y + t * ry};
}

// The report verify gets: the slice, the crossings, and the arcs they name cut to two vertices
// (verify reads an arc's leading constraints from it); the other items are checked elsewhere.
Report crossings_only(const Report& rep) {
  Report r = rep;
  r.arcs.clear();
  r.end_points.clear();
  r.regions.clear();
  for (const Arc& a : rep.arcs) {
    bool used = false;
    for (const Crossing& c : rep.crossings) used = used || c.arcs[0] == a.id || c.arcs[1] == a.id;
    if (!used) continue;
    Arc b = a;
    b.vertices.resize(2);
    b.end_points.clear();
    b.stop_forward = b.stop_backward = {StopKind::steps};
    b.border = BorderRole::unclassified;
    r.arcs.push_back(b);
  }
  return r;
}

verify::VerificationResult verify_crossings(const Report& r) {
  verify::VerifyOptions vo;
  vo.robot = &calibrated();
  vo.pieces = false;
  vo.threads = 2;
  return verify::verify_report(r, vo);
}

TEST(CrossingsN8, TheInteriorIsCrissCrossed) {
  const Listed& l = listed();
  EXPECT_TRUE(l.traced.crossings.empty());  // crossings = false: the tracer listed none
  EXPECT_GE(l.st.listed, 10);
  EXPECT_EQ(long(l.rep.crossings.size()), l.st.listed);
  EXPECT_EQ(l.rep.counts.at("crossings"), l.st.listed);
  EXPECT_EQ(l.rep.counts.at("crossings_certified"), l.st.certified);
  // Every crossing found was proven by Kantorovich on this slice.
  EXPECT_EQ(l.st.certified, l.st.listed);
  EXPECT_GT(l.st.tests, 0);
  EXPECT_GE(l.rep.timings.at("crossings"), 0.0);
  // One note with the figures (and one per list of intersections that are not crossings).
  long summaries = 0;
  for (const std::string& s : l.rep.notes) summaries += s.find("intersections of arc polylines;") != std::string::npos;
  EXPECT_EQ(summaries, 1);
  for (std::size_t k = 0; k < l.rep.crossings.size(); ++k) {
    const Crossing& c = l.rep.crossings[k];
    EXPECT_EQ(c.id, int(k));
    ASSERT_EQ(c.arcs.size(), 2u);
    ASSERT_EQ(c.q.size(), 2u);
    EXPECT_EQ(c.q[0].size(), std::size_t(Q));
    EXPECT_EQ(c.q[1].size(), std::size_t(Q));
    EXPECT_TRUE(c.solved);
  }
}

// The model's equations evaluated here, not through the listing's system: both IK residuals at
// the crossing's pose, each solution's three leading cables at H = T^2, the others below.
// With crossings on (the default), the tracer lists the same crossings itself.
TEST(CrossingsN8, TheTracerListsThem) {
  TraceOptions o = float_options();
  o.crossings = true;
  const Report r = trace_redundant(calibrated(), o);
  const Listed& l = listed();
  ASSERT_EQ(r.crossings.size(), l.rep.crossings.size());
  EXPECT_EQ(r.counts.at("crossings"), l.st.listed);
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    EXPECT_EQ(r.crossings[k].arcs, l.rep.crossings[k].arcs);
    EXPECT_NEAR(r.crossings[k].x, l.rep.crossings[k].x, 1e-12);
    EXPECT_NEAR(r.crossings[k].y, l.rep.crossings[k].y, 1e-12);
  }
}

TEST(CrossingsN8, ResidualsOfBothSolutions) {
  const Listed& l = listed();
  const double T = float_options().T, z = float_options().z;
  for (const Crossing& c : l.rep.crossings) {
    for (int s = 0; s < 2; ++s) {
      const std::vector<double>& q = c.q[s];
      std::array<double, 2 * n + 6> f;
      model().ik_residuals(q.data(), c.x, c.y, z, f.data());
      for (double v : f) EXPECT_LT(std::fabs(v), 1e-8) << "crossing " << c.id << " side " << s;
      const Arc& a = arc(l.rep, c.arcs[s]);
      std::vector<int> lead;
      for (const Leading& ld : a.leading) {
        ASSERT_EQ(ld.kind, ConstraintKind::tension);
        lead.push_back(ld.cable - 1);
      }
      for (int j = 0; j < n; ++j) {
        const double H = q[3 * j] * q[3 * j] + q[3 * j + 1] * q[3 * j + 1];
        if (std::find(lead.begin(), lead.end(), j) != lead.end())
          EXPECT_NEAR(H / (T * T), 1.0, 1e-10) << "crossing " << c.id << " cable " << j + 1;
        else
          EXPECT_LT(H, T * T) << "crossing " << c.id << " cable " << j + 1;
        EXPECT_GT(q[3 * j], 0.0);
        EXPECT_GT(q[3 * j + 2], 0.0);
      }
    }
  }
}

// Two different IK solutions, each the one of its arc: near the arc's polyline, the solution
// interpolated there is close to it, and much closer than the other arc's.
TEST(CrossingsN8, TwoDifferentSolutionsEachOnItsArc) {
  const Listed& l = listed();
  for (const Crossing& c : l.rep.crossings) {
    EXPECT_GT(q_distance(c.q[0], c.q[1]), 1e-2) << "crossing " << c.id;
    for (int s = 0; s < 2; ++s) {
      const Arc& a = arc(l.rep, c.arcs[s]);
      double best = INFINITY, dmin = INFINITY;
      for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) {
        const Vertex &u = a.vertices[k], &v = a.vertices[k + 1];
        const double rx = v.x - u.x, ry = v.y - u.y, l2 = rx * rx + ry * ry;
        const double t = std::clamp(((c.x - u.x) * rx + (c.y - u.y) * ry) / l2, 0.0, 1.0);
        const double d = std::hypot(u.x + t * rx - c.x, u.y + t * ry - c.y);
        dmin = std::min(dmin, d);
        if (d < 0.02) best = std::min(best, q_distance(lerp(u, v, t), c.q[s]));
      }
      EXPECT_LT(dmin, 0.02) << "crossing " << c.id << " off arc " << a.id;
      EXPECT_LT(best, 2e-2) << "crossing " << c.id << " side " << s;
      EXPECT_LT(best, 0.5 * q_distance(c.q[0], c.q[1])) << "crossing " << c.id << " side " << s;
    }
  }
}

// Every intersection of two polylines is accounted for: the same IK solution on both arcs (not a
// crossing), a listed crossing of those arcs, a duplicate of one, or named in the notes.
TEST(CrossingsN8, EveryPolylineIntersectionAccountedFor) {
  const Listed& l = listed();
  const Report& rep = l.traced;
  std::string notes;
  for (const std::string& s : l.rep.notes) notes += s + "\n";
  long hits = 0, same = 0, different = 0;
  for (std::size_t ia = 0; ia < rep.arcs.size(); ++ia)
    for (std::size_t ib = ia; ib < rep.arcs.size(); ++ib) {
      const Arc &A = rep.arcs[ia], &B = rep.arcs[ib];
      if (A.leading.size() != 3 || B.leading.size() != 3) continue;
      for (std::size_t i = 0; i + 1 < A.vertices.size(); ++i)
        for (std::size_t j = ia == ib ? i + 2 : 0; j + 1 < B.vertices.size(); ++j) {
          if (ia == ib && A.closed && i == 0 && j + 2 == A.vertices.size()) continue;
          const auto h = cross(A.vertices[i], A.vertices[i + 1], B.vertices[j], B.vertices[j + 1]);
          if (!h) continue;
          ++hits;
          if (q_distance(lerp(A.vertices[i], A.vertices[i + 1], (*h)[0]), lerp(B.vertices[j], B.vertices[j + 1], (*h)[1])) <
              1e-3) {
            ++same;
            continue;
          }
          ++different;
          // A duplicate may be listed under a split piece of the same curve (same leading cables).
          auto same_curve = [&](int id, const Arc& X) { return arc(rep, id).cables() == X.cables(); };
          bool found = false;
          for (const Crossing& c : l.rep.crossings) {
            const bool pair = (same_curve(c.arcs[0], A) && same_curve(c.arcs[1], B)) ||
                              (same_curve(c.arcs[0], B) && same_curve(c.arcs[1], A));
            found = found || pair;
          }
          const std::string name = "arcs " + std::to_string(A.id) + " x " + std::to_string(B.id) + " at (";
          EXPECT_TRUE(found || notes.find(name) != std::string::npos)
              << name << (*h)[2] << ", " << (*h)[3] << ") neither listed nor in the notes";
        }
    }
  EXPECT_EQ(hits, l.st.hits);
  EXPECT_EQ(hits, l.rep.counts.at("crossing_hits"));
  EXPECT_EQ(l.st.hits, l.st.same_solution + l.st.listed + l.st.duplicates + l.st.unsolved);
  EXPECT_EQ(same + l.st.joined, l.st.same_solution);
  EXPECT_EQ(different, l.st.listed + l.st.duplicates + l.st.unsolved + l.st.joined);
  EXPECT_EQ(l.rep.counts.at("crossing_hits_undecided"), l.st.unsolved);
}

// verify/ re-proves each certified crossing from the robot file (Krawczyk on its own
// CrossingSystem<8>, side conditions, the two solutions apart), and refuses one moved by 0.1 mm.
TEST(CrossingsN8, VerifyProvesThemAndRefusesAMovedOne) {
  const Listed& l = listed();
  ASSERT_FALSE(l.rep.crossings.empty());
  const Report r = crossings_only(l.rep);
  const verify::VerificationResult v = verify_crossings(r);
  long proven = 0;
  for (const verify::ItemResult& it : v.items) {
    if (it.kind != verify::ItemKind::crossing) continue;
    const Crossing& c = l.rep.crossings.at(it.index);
    if (c.certified) {
      EXPECT_TRUE(it.certified) << "crossing " << c.id << ": " << it.reason;
    }
    proven += it.certified;
  }
  EXPECT_EQ(proven, l.st.certified);

  Report moved = r;
  moved.crossings[0].x += 1e-4;
  const verify::VerificationResult w = verify_crossings(moved);
  bool seen = false;
  for (const verify::ItemResult& it : w.items)
    if (it.kind == verify::ItemKind::crossing && it.index == 0) {
      seen = true;
      EXPECT_FALSE(it.certified);
    }
  EXPECT_TRUE(seen);
}

// Arcs that are not border arcs of n - 5 cables (H1's stationary pieces) are skipped, and a
// listing on two arcs that cross finds their crossing again.
TEST(CrossingsN8, SkipsArcsWithoutThreeLeadingCables) {
  const Listed& l = listed();
  ASSERT_FALSE(l.rep.crossings.empty());
  const Crossing& c = l.rep.crossings[0];
  Report two = l.traced;
  two.arcs.clear();
  two.arcs.push_back(arc(l.traced, c.arcs[0]));
  if (c.arcs[1] != c.arcs[0]) two.arcs.push_back(arc(l.traced, c.arcs[1]));
  Report again = two;
  const wd::RedundantCrossingStats st = list(again);
  EXPECT_GE(st.listed, 1);
  bool found = false;
  for (const Crossing& d : again.crossings)
    found = found || (std::hypot(d.x - c.x, d.y - c.y) < 1e-9 && q_distance(d.q[0], c.q[0]) < 1e-9);
  EXPECT_TRUE(found);

  Report cut = two;
  cut.arcs.back().leading.pop_back();
  const wd::RedundantCrossingStats sc = list(cut);
  EXPECT_EQ(sc.skipped_arcs, 1);
  for (const Crossing& d : cut.crossings) {
    for (int id : d.arcs) {
      EXPECT_NE(id, cut.arcs.back().id);
    }
  }
}

TEST(CrossingsN8, SixCablesIsAnError) {
  const Robot mc = load_robot(kRobots + "marionet-crane.json");
  const CdprModel m(mc);
  TraceOptions o;
  o.z = 2.0;
  o.T = 505.0;
  Report rep;
  wd::RedundantCrossingOptions co;
  EXPECT_THROW(wd::list_redundant_crossings(m, wd::border_constraints(o, m), co, rep), std::invalid_argument);
}

}  // namespace
