// Plane geometry of the tracer on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "catena/workspace/geometry.hpp"

using namespace catena::workspace;

TEST(Geometry, AreaAndInside) {
  const Polyline sq{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(signed_area(sq), 2.0);
  Polyline rev(sq.rbegin(), sq.rend());
  EXPECT_DOUBLE_EQ(signed_area(rev), -2.0);
  EXPECT_TRUE(point_in_polygon(sq, {1.0, 0.5}));
  EXPECT_FALSE(point_in_polygon(sq, {2.5, 0.5}));
  const P2 t = unit_tangent({0, 0}, {3, 4});
  EXPECT_DOUBLE_EQ(t[0], 0.6);
  EXPECT_DOUBLE_EQ(t[1], 0.8);
}

TEST(Geometry, PolylineCrossings) {
  Polyline a, b;
  for (int k = 0; k <= 100; ++k) {
    const double x = -1.0 + 0.02 * k;
    a.push_back({x, x * x});        // parabola
    b.push_back({x, 0.2601});       // line y = 0.51^2, between vertices
  }
  const auto hits = polyline_crossings(a, b);
  ASSERT_EQ(hits.size(), 2u);
  for (const auto& h : hits) EXPECT_NEAR(std::fabs(h.p[0]), 0.51, 1e-3);
  EXPECT_TRUE(polyline_crossings(a, Polyline{{-1, -1}, {1, -1}}).empty());
}

TEST(Geometry, LoopClosure) {
  Polyline path;
  for (int k = 0; k < 60; ++k) path.push_back({std::cos(0.1 * k), std::sin(0.1 * k)});
  // 60 steps of 0.1 rad: the next one passes the start within 0.03.
  EXPECT_TRUE(closes_loop(path, {std::cos(6.3), std::sin(6.3)}, 0.05));
  EXPECT_FALSE(closes_loop(Polyline(path.begin(), path.begin() + 30), {std::cos(3.0), std::sin(3.0)}, 0.05));
}

TEST(Geometry, ArrangementOfTwoCrossingSquares) {
  // Two unit squares overlapping in [0.5, 1] x [0, 1]: three bounded faces, areas 0.5 each.
  const Polyline s1{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const Polyline s2{{0.5, 0}, {1.5, 0}, {1.5, 1}, {0.5, 1}, {0.5, 0}};
  const auto faces = arrangement_faces({s1, s2}, 1e-9);
  ASSERT_EQ(faces.size(), 3u);
  double total = 0.0;
  for (const Face& f : faces) {
    EXPECT_NEAR(f.area, 0.5, 1e-12);
    total += f.area;
    const auto p = interior_point(f);
    ASSERT_TRUE(p);
    EXPECT_TRUE(point_in_polygon(f.polygon, *p));
  }
  EXPECT_NEAR(total, 1.5, 1e-12);
}

TEST(Geometry, ArrangementWithHoleAndDanglingArc) {
  const Polyline outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}};
  const Polyline inner{{1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}};
  const Polyline spike{{4, 2}, {5, 2}};  // touches the outer square, bounds nothing
  const auto faces = arrangement_faces({outer, inner, spike}, 1e-9);
  ASSERT_EQ(faces.size(), 2u);
  double big = std::max(faces[0].area, faces[1].area), small = std::min(faces[0].area, faces[1].area);
  EXPECT_NEAR(big, 15.0, 1e-12);  // 16 minus the hole
  EXPECT_NEAR(small, 1.0, 1e-12);
}
