// verify/ for 8 cables (COGIRO, calibrated geometry): a border arc with three leading cables,
// built here from the tension margin (robots/redundant.hpp) and the 25 x 25 border system, is
// re-proved vertex by vertex and piece by piece; tampered copies are refused; compare works on it.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "catena/report/report.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/newton.hpp"
#include "catena/verify/compare.hpp"
#include "catena/verify/mpfr_support.hpp"
#include "catena/verify/multipliers.hpp"
#include "catena/verify/verify.hpp"
#include "redundant_oracles.hpp"
#include "stated_bounds.hpp"

namespace {

using namespace catena;
using namespace catena::verify;
using workspace::Report;
using workspace::BorderRole;
using workspace::CableModel;
using workspace::ConstraintKind;
using workspace::StopKind;

constexpr double kT = 470.0, kZ = 2.0;

// A border point on the line y = y0 with x in [5.5, 6]: bisection of margin(x) - T, then the
// active triplet's 25 x 25 system (x free) by Newton from the argmin.
struct BorderPoint {
  double x = 0.0, y = 0.0;
  std::vector<double> q;
  std::vector<int> leading;
};

BorderPoint border_on(const CdprModel& m, double y0, const std::vector<int>& want = {}) {
  double lo = 5.5, hi = 6.0;
  TensionMargin t;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    TensionMarginOptions o;
    if (!t.q.empty()) o.q0 = t.q;
    const TensionMargin tm = tension_margin(m, Eigen::Vector3d(mid, y0, kZ), o);
    if (!tm.ok) break;
    t = tm;
    (tm.margin < kT ? lo : hi) = mid;
  }
  BorderPoint b;
  b.leading = want.empty() ? t.active : want;
  if (b.leading.size() != 3) return b;
  std::array<Limit, 3> lim;
  for (int j = 0; j < 3; ++j) lim[j] = {LimitKind::tension_b, b.leading[j], kT};
  const BorderSystem<8, 3> sys(m, lim, Eigen::Vector3d(0.0, y0, kZ), 0);
  std::array<double, 25> x;
  std::copy(t.q.begin(), t.q.end(), x.begin());
  x[24] = 0.5 * (lo + hi);
  NewtonOptions no;
  no.max_iterations = 30;
  if (!newton(sys, x, no).converged) return b;
  b.x = x[24];
  b.y = y0;
  b.q.assign(x.begin(), x.begin() + 24);
  return b;
}

Report arc_report(const CdprModel& m, const Robot& robot) {
  Report r;
  r.robot = robot.name;
  r.cables = 8;
  r.slice.z = kZ;
  r.slice.T = kT;
  for (const auto& A : m.A) r.anchors.push_back({A.x(), A.y(), A.z()});
  workspace::Arc a;
  a.id = 0;
  a.kind = ConstraintKind::tension;
  a.border = BorderRole::outer;
  const BorderPoint first = border_on(m, 0.0);
  EXPECT_EQ(first.leading.size(), 3u);
  for (int c : first.leading) a.leading.push_back({ConstraintKind::tension, c + 1});
  for (double y : {0.0, 0.01, 0.02}) {
    const BorderPoint b = border_on(m, y, first.leading);
    EXPECT_FALSE(b.q.empty()) << "no border point at y = " << y;
    a.vertices.push_back({b.x, b.y, b.q, false, 0.0});
  }
  state_pieces(a);
  r.arcs.push_back(a);
  return r;
}

const Robot& calibrated() {
  static const Robot r = load_robot(std::string(CATENA_SOURCE_DIR) + "/robots/cogiro-calibrated.json");
  return r;
}

std::set<std::string> refused(const VerificationResult& v) {
  std::set<std::string> s;
  for (const auto& it : v.items)
    if (!it.certified) s.insert(std::string(to_string(it.kind)) + " " + std::to_string(it.index) + ": " + it.reason);
  return s;
}

TEST(Verify8, ABorderArcWithThreeLeadingCablesIsCertified) {
  const CdprModel m(calibrated());
  const Report r = arc_report(m, calibrated());
  ASSERT_EQ(r.arcs[0].vertices.size(), 3u);
  const VerificationResult v = verify_report(r);
  EXPECT_TRUE(v.all_certified()) << [&] {
    std::string s;
    for (const auto& x : refused(v)) s += x + "\n";
    return s;
  }();
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 3);
  EXPECT_EQ(v.by_kind.at(ItemKind::piece).first, 2);
  EXPECT_EQ(v.by_kind.at(ItemKind::arc).first, 1);
  EXPECT_EQ(v.by_kind.at(ItemKind::border).first, 1);  // the arc is labelled outer: multipliers > 0
  // The same at 113 bits.
  VerifyOptions o;
  o.precision = 113;
  o.pieces = false;
  const VerificationResult w = verify_report(r, o);
  EXPECT_EQ(w.by_kind.at(ItemKind::vertex).first, 3);
  // At this border point the min-max over the variety equals T (locally): the multipliers of the
  // three leading cables, certified over a box around the vertex, are all positive.
  const auto& v0 = r.arcs[0].vertices[0];
  std::vector<Interval> box;
  for (double q : v0.q) box.push_back(Interval(q - 1e-9 * (1 + std::fabs(q)), q + 1e-9 * (1 + std::fabs(q))));
  std::vector<int> lead;
  for (const auto& l : r.arcs[0].leading) lead.push_back(l.cable - 1);
  const CertifiedMultipliers cm = certified_minmax_multipliers(m, Eigen::Vector3d(v0.x, v0.y, kZ), box, lead);
  EXPECT_TRUE(cm.all_positive()) << cm.status;
  const TensionMargin t = tension_margin(m, Eigen::Vector3d(v0.x, v0.y, kZ));
  ASSERT_TRUE(t.ok);
  EXPECT_NEAR(t.margin, kT, 1e-6);
}

TEST(Verify8, TamperedCopiesAreRefused) {
  const CdprModel m(calibrated());
  const Report r = arc_report(m, calibrated());
  ASSERT_EQ(r.arcs[0].vertices.size(), 3u);
  {  // One unstrained length changed in its sixth digit.
    Report t = r;
    t.arcs[0].vertices[1].q[3 * 2 + 2] *= 1.0 + 1e-6;
    const VerificationResult v = verify_report(t);
    bool vertex1 = false;
    for (const auto& it : v.items)
      if (it.kind == ItemKind::vertex && it.index == 1) vertex1 = !it.certified;
    EXPECT_TRUE(vertex1);
    EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 2);
    EXPECT_EQ(v.by_kind.at(ItemKind::arc).second, 1);
  }
  {  // A vertex moved by a micrometre along the arc's normal.
    Report t = r;
    t.arcs[0].vertices[2].x += 1e-6;
    EXPECT_EQ(verify_report(t).by_kind.at(ItemKind::vertex).second, 1);
  }
  {  // Another cable in place of a leading one: nothing of the arc holds.
    Report t = r;
    const int c = t.arcs[0].leading[2].cable;
    t.arcs[0].leading[2].cable = c == 1 ? 3 : 1;
    const VerificationResult v = verify_report(t);
    EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 0);
    EXPECT_EQ(v.by_kind.at(ItemKind::arc).second, 1);
  }
  {  // Two leading cables only: an 8-cable arc needs three.
    Report t = r;
    t.arcs[0].leading.pop_back();
    const VerificationResult v = verify_report(t);
    EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 0);
  }
  {  // A vertex with 18 unknowns (a 6-cable q).
    Report t = r;
    t.arcs[0].vertices[0].q.resize(18);
    EXPECT_EQ(verify_report(t).by_kind.at(ItemKind::vertex).second, 1);
  }
  {  // The report's cable count differs from the robot file.
    Report t = r;
    t.cables = 6;
    EXPECT_THROW(verify_report(t), InputError);
  }
}

TEST(Verify8, CompareWorksOnEightCableReports) {
  const CdprModel m(calibrated());
  const Report r = arc_report(m, calibrated());
  const Comparison same = compare_reports(r, r);
  EXPECT_EQ(same.matched.size(), 1u);
  EXPECT_LE(same.max_hausdorff, 1e-12);  // segment sampling rounds
  Report s = r;
  for (auto& v : s.arcs[0].vertices) v.x += 1e-3;
  const Comparison c = compare_reports(r, s);
  ASSERT_EQ(c.matched.size(), 1u);
  EXPECT_NEAR(c.max_hausdorff, 1e-3, 2e-4);
  // Through the JSON schema: 24 unknowns per vertex, three leading cables.
  const Report back = workspace::report_from_json_text(workspace::to_json_text(r));
  EXPECT_EQ(back.arcs[0].leading.size(), 3u);
  EXPECT_EQ(back.arcs[0].vertices[0].q.size(), 24u);
}

// Piece 114 of arc 49 (cables 1, 2, 3) of the certified T = 470 N calibrated slice, near
// (-5.71, 0.11): its two tubes (one bisection) have radii that differ so that each tube's
// enclosure at the shared parameter overhangs the other's uniqueness region in a different
// component (Fx_6 one way, Fx_4 the other). The link is then proven by Krawczyk at the shared
// parameter over a box holding both enclosures; it used to be refused.
TEST(Verify8, TubesWhoseEnclosuresOverhangEachOtherAreLinked) {
  const CdprModel m(calibrated());
  Report r;
  r.robot = calibrated().name;
  r.cables = 8;
  r.slice.z = kZ;
  r.slice.T = kT;
  for (const auto& A : m.A) r.anchors.push_back({A.x(), A.y(), A.z()});
  workspace::Arc a;
  a.id = 49;
  a.kind = ConstraintKind::tension;
  for (int c : {1, 2, 3}) a.leading.push_back({ConstraintKind::tension, c});
  a.vertices.push_back({-5.716481563960411, 0.14271652157526526,
                        {393.7705049221498, -256.6023956500702, 6.303492144619236, 431.87386219488866,
                         -185.43183964160616, 6.209595297170876, 396.8754995568174, -251.77338590789665,
                         6.448330729054679, 417.66973569143204, -198.65732005738596, 5.740827061898603,
                         172.50651578337988, -37.82535948280332, 14.610985662343289, 101.15142836275587,
                         -14.175069844459479, 13.881412937698665, 76.3656142581946, -15.072289413933845,
                         14.120644347415821, 148.92562375025526, -21.46234000184439, 14.525112280277902},
                        false, 0.0});
  a.vertices.push_back({-5.709703574080813, 0.08021652157526526,
                        {392.509382867658, -258.52733774370984, 6.257262714908277, 431.14416308326236,
                         -187.12218104552238, 6.154641683191286, 398.18602361341414, -249.6955958741315,
                         6.501129597543615, 418.32295166635384, -196.6346644000562, 5.79541355162206,
                         168.21385303626244, -36.7245049432301, 14.625008622815335, 96.44610841751316,
                         -13.284089775796422, 13.900224052110014, 81.92888273228888, -16.548122488384678,
                         14.08925654806619, 154.301669193438, -22.463503729168906, 14.496928015325716},
                        false, 0.0});
  state_pieces(a);
  r.arcs.push_back(a);
  for (int bits : {53, 113}) {
    VerifyOptions o;
    o.precision = bits;
    const VerificationResult v = verify_report(r, o);
    EXPECT_TRUE(v.all_certified()) << bits << " bits: " << [&] {
      std::string s;
      for (const auto& x : refused(v)) s += x + "\n";
      return s;
    }();
    ASSERT_EQ(v.by_kind.at(ItemKind::piece).first, 1);
    for (const auto& it : v.items)
      if (it.kind == ItemKind::piece) {
        EXPECT_GE(it.boxes, 2);  // the case needs a link between two tubes
        // The curve stays within a few mm of the 6.3 cm chord.
        EXPECT_GT(it.hausdorff, 0.0);
        EXPECT_LT(it.hausdorff, 5e-3);
      }
  }
}

// Vertex 18 of arc 25 (cables 1, 2, 7) of the certified calibrated slice, near (-3.76, -2.67):
// cable 5 is nearly slack (Fx 1.28 N, L0 58.8 m) and the vertical force of cable 6 passes through
// zero along the arc (-1.5 mN here). A box of 1e-9 relative to that number (1e-12 N) is narrower
// than the rounding of the other numbers propagates to it, and the vertex was refused; the box is
// now relative to max(|value|, 1).
TEST(Verify8, AVertexWithANumberNearZeroIsCertified) {
  const CdprModel m(calibrated());
  Report r;
  r.robot = calibrated().name;
  r.cables = 8;
  r.slice.z = kZ;
  r.slice.T = kT;
  for (const auto& A : m.A) r.anchors.push_back({A.x(), A.y(), A.z()});
  workspace::Arc a;
  a.id = 25;
  a.kind = ConstraintKind::tension;
  for (int c : {1, 2, 7}) a.leading.push_back({ConstraintKind::tension, c});
  a.vertices.push_back({-3.7628220752858628, -2.6710549428261148,
                        {371.2197948132627, -288.2635321000545, 5.6200289982230425, 403.86167530425075,
                         -240.4074608252496, 4.80974683502541, 379.10290482336904, -148.7437969727329,
                         9.352911818634086, 309.36727642924933, -87.10678833846309, 8.903311045122113,
                         1.2762858905843455, 17.345489231276854, 58.75078160315657, 22.804782099775046,
                         -0.0015495433576476786, 13.703131442806825, 448.6556721885463, -140.02888206739243,
                         11.439893851771325, 454.51245216447563, -93.79347938402671, 11.906785906978165},
                        false, 0.0});
  a.vertices.push_back({-3.768849345424714, -2.6618910623786025,
                        {371.18789653183114, -288.3046053539114, 5.619238021851616, 403.9062164772573,
                         -240.33262011434675, 4.811226024166739, 381.33204416347, -149.82675365868917,
                         9.342961994693008, 311.7883689592911, -87.92925769988018, 8.892816030881022,
                         1.227497716176389, 19.177774400576684, 64.58559823743842, 20.322298228418436,
                         0.46141319410367276, 13.721751460467676, 448.6866617625714, -139.9295521194856,
                         11.44761793630517, 457.26199313056816, -94.31639864836717, 11.914257119103546},
                        false, 0.0});
  state_pieces(a);
  r.arcs.push_back(a);
  const VerificationResult v = verify_report(r);
  EXPECT_TRUE(v.all_certified()) << [&] {
    std::string s;
    for (const auto& x : refused(v)) s += x + "\n";
    return s;
  }();
  EXPECT_EQ(v.by_kind.at(ItemKind::vertex).first, 2);
  for (const auto& it : v.items)
    if (it.kind == ItemKind::vertex) {
      EXPECT_LE(it.radius, 1e-8);     // the pose is still pinned to 1e-8 m
      EXPECT_EQ(it.tolerance, 1e-9);  // at the tolerance asked for
    }
  {  // Fz_6 off by 1e-6 N (a thousandth of itself): refused, the box is still tight (also with the
     // retry in a box of 1e-8).
    Report t = r;
    t.arcs[0].vertices[0].q[16] += 1e-6;
    EXPECT_EQ(verify_report(t).by_kind.at(ItemKind::vertex).first, 1);
  }
}

}  // namespace

namespace {

// The stationarity system of a border point's multipliers, assembled cable by cable (linear) and
// from the whole KKT family in Dual<I, 24> (linear_generic), over a box around the point: both
// must hold the exact A and b at random points of the box (MPFR, 113 bits), and the per-cable
// assembly must not be wider than the generic one by more than a rounding margin.
TEST(Verify8, StationarityMatrixPerCableEnclosesTheExactOne) {
  const CdprModel m(calibrated());
  const BorderPoint b = border_on(m, 0.0);
  ASSERT_EQ(b.leading.size(), 3u);
  // The three tensions at T, v_j = H_j / T^2 - 1, stationarity rows scaled by T.
  auto at_T = [&](int j) { return Limit{LimitKind::tension_b, b.leading[j], kT}; };
  const KktFamily<8, 3> fam{&m, {at_T(0), at_T(1), at_T(2)}, {1.0, 1.0, 1.0}, kZ, kT};
  using AM = catena::verify::detail::ArcMultipliers<Interval, 8>;
  const AM am{fam};
  std::array<double, 26> c;
  std::copy(b.q.begin(), b.q.end(), c.begin());
  c[24] = b.x;
  c[25] = b.y;
  std::array<Interval, 26> u;
  for (int i = 0; i < 26; ++i) {
    const double r = 1e-4 * std::max(1.0, std::fabs(c[i]));
    u[i] = Interval(c[i] - r, c[i] + r);
  }
  const AM::Linear fast = am.linear(u.data()), generic = am.linear_generic(u.data());
  double wf = 0.0, wg = 0.0;
  for (int r = 0; r < AM::Q; ++r)
    for (int k = 0; k < AM::C; ++k) {
      wf += fast.A[r][k].upper() - fast.A[r][k].lower();
      wg += generic.A[r][k].upper() - generic.A[r][k].lower();
    }
  EXPECT_GT(wf, 0.0);
  EXPECT_LE(wf, 1.01 * wg);
  const catena::verify::detail::ArcMultipliers<MpfrInterval, 8> exact{fam};
  MpfrInterval::PrecisionScope bits(113);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    std::array<MpfrInterval, 26> p;
    for (int i = 0; i < 26; ++i)
      p[i] = MpfrInterval(std::uniform_real_distribution<double>(u[i].lower(), u[i].upper())(rng));
    const auto L = exact.linear_generic(p.data());
    auto inside = [](const MpfrInterval& e, const Interval& x) { return x.lower() <= e.lo_down() && e.hi_up() <= x.upper(); };
    for (int r = 0; r < AM::Q; ++r) {
      EXPECT_TRUE(inside(L.b[r], fast.b[r])) << "b row " << r;
      EXPECT_TRUE(inside(L.b[r], generic.b[r])) << "b row " << r;
      for (int k = 0; k < AM::C; ++k) {
        EXPECT_TRUE(inside(L.A[r][k], fast.A[r][k])) << "A " << r << ", " << k;
        EXPECT_TRUE(inside(L.A[r][k], generic.A[r][k])) << "A " << r << ", " << k;
      }
    }
  }
}

}  // namespace
