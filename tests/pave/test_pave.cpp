// The paving against independent computations: the certified IK enumeration at random poses,
// the traced border's area, and verify's refusal of tampered cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

#include "catena/certify/certify.hpp"
#include "catena/pave/pave.hpp"
#include "catena/robots/ik_enumeration.hpp"
#include "catena/verify/cell_proof.hpp"
#include "catena/verify/paving.hpp"
#include "catena/workspace/trace_request.hpp"

namespace {

using namespace catena;
using workspace::Cell;
using workspace::CellKind;
using workspace::Paving;

const Robot& crane() {
  static const Robot r = load_robot(std::string(CATENA_ROBOTS_DIR) + "/marionet-crane.json");
  return r;
}

workspace::TraceOptions slice_options(std::optional<double> T = {}) {
  workspace::TraceRequest q;
  q.T = T;
  return workspace::trace_options(crane(), q);
}

pave::PavingOptions paving_options() {
  pave::PavingOptions po;
  po.min_cell = 0.02;
  po.threads = 2;
  return po;
}

// The default slice (z = 2 m, T = 505 N), paved once for all tests.
const Paving& paving() {
  static const Paving p = pave::pave(crane(), slice_options(), paving_options());
  return p;
}

const Cell* cell_at(const Paving& p, double x, double y) {
  for (const Cell& c : p.cells)
    if (c.x0 <= x && x < c.x1 && c.y0 <= y && y < c.y1) return &c;
  return nullptr;
}

verify::VerifyOptions verify_options() {
  verify::VerifyOptions o;
  o.robot = &crane();
  o.threads = 2;
  return o;
}

TEST(Pave, DecidesMostOfTheWindowAndEveryKindOccurs) {
  const Paving& p = paving();
  const double window = (p.window[1] - p.window[0]) * (p.window[3] - p.window[2]);
  EXPECT_NEAR(p.inside_area + p.outside_area + p.undecided_area, window, 1e-9 * window);
  EXPECT_GT(p.counts.at("cells_inside"), 0);
  EXPECT_GT(p.counts.at("cells_outside"), 0);
  EXPECT_GT(p.inside_area, 1.0);
  EXPECT_GT(p.outside_area, 0.5 * window);
  // The start pose is in the workspace: its cell is inside or undecided, never outside.
  const Cell* c = cell_at(p, p.slice.start_x, p.slice.start_y);
  ASSERT_NE(c, nullptr);
  EXPECT_NE(c->kind, CellKind::outside);
}

// Random poses, each classified by the certified IK enumeration: an inside cell with no admissible
// solution, or an outside cell with one, is a contradiction. Half the poses are uniform over the
// window, half uniform over the inside cells (a few per cent of the window). CATENA_PAVE_POSES sets
// the count (10^4 for the full check; the suite runs fewer).
TEST(Pave, RandomPosesAgreeWithTheCertifiedEnumeration) {
  const Paving& p = paving();
  const CdprModel model(crane(), slice_options().rpy);
  int poses = 160;
  if (const char* e = std::getenv("CATENA_PAVE_POSES")) poses = std::max(2, std::atoi(e));
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> ux(p.window[0], p.window[1]), uy(p.window[2], p.window[3]), unit(0.0, 1.0);
  std::vector<const Cell*> inside_cells;
  std::vector<double> weights;
  for (const Cell& c : p.cells)
    if (c.kind == CellKind::inside) {
      inside_cells.push_back(&c);
      weights.push_back(c.area());
    }
  ASSERT_FALSE(inside_cells.empty());
  std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
  IkEnumerationOptions eo;
  eo.L_max = verify::length_bound(p.slice);
  int inside = 0, outside = 0, undecided = 0, unsure = 0;
  for (int k = 0; k < poses; ++k) {
    double x, y;
    if (k % 2 == 0) {
      x = ux(rng);
      y = uy(rng);
    } else {
      const Cell& c = *inside_cells[pick(rng)];
      x = c.x0 + (c.x1 - c.x0) * unit(rng);
      y = c.y0 + (c.y1 - c.y0) * unit(rng);
    }
    const Cell* c = cell_at(p, x, y);
    ASSERT_NE(c, nullptr) << "no cell holds (" << x << ", " << y << ")";
    if (c->kind == CellKind::undecided) {
      ++undecided;
      continue;
    }
    const IkEnumeration e = enumerate_ik(model, Eigen::Vector3d(x, y, p.slice.z), p.slice.T, eo);
    if (c->kind == CellKind::inside) {
      ++inside;
      if (e.solutions.empty()) {
        // The enumeration may leave a solution undecided; then it cannot contradict.
        EXPECT_FALSE(e.undecided.empty()) << "inside cell, no IK solution at (" << x << ", " << y << ")";
        ++unsure;
      }
    } else {
      ++outside;
      EXPECT_TRUE(e.solutions.empty()) << "outside cell, an admissible IK solution at (" << x << ", " << y << ")";
    }
  }
  std::printf("poses: %d inside, %d outside, %d undecided, %d left undecided by the enumeration\n", inside, outside,
              undecided, unsure);
  EXPECT_GE(inside, poses / 2 - 1);
  EXPECT_GT(outside, poses / 4);
}

TEST(Pave, VerifyProvesEveryCell) {
  const Paving& p = paving();
  const verify::PavingVerification v = verify::verify_paving(p, verify_options());
  EXPECT_TRUE(v.all_proven()) << v.refused.size() << " refused, first: "
                              << (v.refused.empty() ? "" : v.refused[0].reason);
  EXPECT_EQ(v.inside, p.counts.at("cells_inside"));
  EXPECT_EQ(v.outside, p.counts.at("cells_outside"));
}

// The traced border's region lies between the paving's certified bounds.
TEST(Pave, AreaBoundsBracketTheTracedRegion) {
  const Paving& p = paving();
  const workspace::Report rep = verify::trace(crane(), slice_options());
  const double window = (p.window[1] - p.window[0]) * (p.window[3] - p.window[2]);
  EXPECT_LE(p.inside_area, rep.union_area);
  EXPECT_GE(window - p.outside_area, rep.union_area);
}

template <class F>
Paving tampered(F f) {
  Paving t = paving();
  f(t);
  return t;
}

long first_of(const Paving& p, CellKind k) {
  for (std::size_t i = 0; i < p.cells.size(); ++i)
    if (p.cells[i].kind == k) return long(i);
  return -1;
}

TEST(Pave, TamperedCellsAreRefused) {
  const long in = first_of(paving(), CellKind::inside), out = first_of(paving(), CellKind::outside);
  ASSERT_GE(in, 0);
  ASSERT_GE(out, 0);
  // Verify on the tampered cell alone (verify_paving does not need the tiling: the reader checks it).
  auto refused = [](Paving t, long idx) {
    t.cells = {t.cells[idx]};
    return verify::verify_paving(t, verify_options()).refused.size() == 1;
  };
  // An outside cell's direction reversed (zero forces are admissible and give y . w_ext < 0, so
  // -y cannot prove the cell).
  EXPECT_TRUE(refused(tampered([&](Paving& t) {
                        for (double& y : t.cells[out].outside.y) y = -y;
                      }),
                      out));
  // An outside cell labelled inside with an inside cell's certificate (soundness: no inside proof
  // can succeed on a cell proven outside).
  EXPECT_TRUE(refused(tampered([&](Paving& t) {
                        t.cells[out].kind = CellKind::inside;
                        t.cells[out].inside = t.cells[in].inside;
                      }),
                      out));
  // An inside cell's sheet flipped.
  EXPECT_TRUE(refused(tampered([&](Paving& t) { t.cells[in].inside.sheet = -t.cells[in].inside.sheet; }), in));
  // An inside cell's centre moved by more than its radius (L0 of cable 1).
  EXPECT_TRUE(refused(tampered([&](Paving& t) {
                        auto& c = t.cells[in].inside;
                        c.u[2] += 10.0 * c.radius[2] + 1e-3;
                      }),
                      in));
  // An inside cell's certificate carried onto an outside cell's box: no proof can succeed there.
  EXPECT_TRUE(refused(tampered([&](Paving& t) {
                        const Cell o = t.cells[out];
                        t.cells[in].x0 = o.x0;
                        t.cells[in].x1 = o.x1;
                        t.cells[in].y0 = o.y0;
                        t.cells[in].y1 = o.y1;
                      }),
                      in));
  // A derived window shrunk.
  const auto v = verify::verify_paving(tampered([](Paving& t) { t.window[1] -= 1.0; }), verify_options());
  EXPECT_FALSE(v.window_proven);
}

TEST(Pave, RefusesBadOptions) {
  pave::PavingOptions po = paving_options();
  po.min_cell = 0.0;
  EXPECT_THROW(pave::pave(crane(), slice_options(), po), std::invalid_argument);
  po = paving_options();
  po.window = std::array<double, 4>{1.0, 0.0, 0.0, 1.0};
  EXPECT_THROW(pave::pave(crane(), slice_options(), po), std::invalid_argument);
}

}  // namespace
