#include "catena/workspace/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace catena::workspace {

P2 unit_tangent(const P2& a, const P2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double n = std::hypot(dx, dy);
  if (n == 0.0) return {0.0, 0.0};
  return {dx / n, dy / n};
}

double signed_area(const Polyline& p) {
  double s = 0.0;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const P2& a = p[k];
    const P2& b = p[(k + 1) % n];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * s;
}

bool point_in_polygon(const Polyline& poly, const P2& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const P2& a = poly[i];
    const P2& b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
      if (p[0] < x) in = !in;
    }
  }
  return in;
}

std::optional<SegmentHit> segment_crossing(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double rx = b[0] - a[0], ry = b[1] - a[1];
  const double sx = d[0] - c[0], sy = d[1] - c[1];
  const double den = rx * sy - ry * sx;
  if (den == 0.0) return std::nullopt;  // parallel (collinear overlaps are not crossings)
  const double qx = c[0] - a[0], qy = c[1] - a[1];
  const double t = (qx * sy - qy * sx) / den;
  const double u = (qx * ry - qy * rx) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return SegmentHit{t, u, {a[0] + t * rx, a[1] + t * ry}};
}

std::vector<PolylineHit> polyline_crossings(const Polyline& a, const Polyline& b) {
  std::vector<PolylineHit> hits;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const double axl = std::min(a[i][0], a[i + 1][0]), axh = std::max(a[i][0], a[i + 1][0]);
    const double ayl = std::min(a[i][1], a[i + 1][1]), ayh = std::max(a[i][1], a[i + 1][1]);
    for (std::size_t j = 0; j + 1 < b.size(); ++j) {
      if (std::max(b[j][0], b[j + 1][0]) < axl || std::min(b[j][0], b[j + 1][0]) > axh) continue;
      if (std::max(b[j][1], b[j + 1][1]) < ayl || std::min(b[j][1], b[j + 1][1]) > ayh) continue;
      if (auto h = segment_crossing(a[i], a[i + 1], b[j], b[j + 1])) hits.push_back({i, j, h->t, h->u, h->p});
    }
  }
  return hits;
}

double distance_to_segment(const P2& p, const P2& a, const P2& b) {
  const double rx = b[0] - a[0], ry = b[1] - a[1];
  const double l2 = rx * rx + ry * ry;
  double t = l2 > 0.0 ? ((p[0] - a[0]) * rx + (p[1] - a[1]) * ry) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * rx, p[1] - a[1] - t * ry);
}

bool closes_loop(const Polyline& path, const P2& p, double tol) {
  if (path.size() < 3) return false;
  const P2& first = path.front();
  bool left = false;
  for (const P2& v : path)
    if (std::hypot(v[0] - first[0], v[1] - first[1]) > 4.0 * tol) { left = true; break; }
  if (!left) return false;
  return distance_to_segment(first, path.back(), p) <= tol;
}

namespace {

struct Snapper {
  double snap;
  std::map<std::pair<long long, long long>, std::vector<int>> grid;
  std::vector<P2> nodes;
  int find_or_add(const P2& p) {
    const long long gx = (long long)std::floor(p[0] / snap), gy = (long long)std::floor(p[1] / snap);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({gx + dx, gy + dy});
        if (it == grid.end()) continue;
        for (int id : it->second)
          if (std::hypot(nodes[id][0] - p[0], nodes[id][1] - p[1]) <= snap) return id;
      }
    nodes.push_back(p);
    grid[{gx, gy}].push_back(int(nodes.size()) - 1);
    return int(nodes.size()) - 1;
  }
};

int find_root(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

std::vector<Face> arrangement_faces(const std::vector<Polyline>& curves, double snap) {
  struct Seg {
    int curve;
    P2 a, b;
    std::vector<std::pair<double, P2>> cuts;
  };
  std::vector<Seg> segs;
  for (int c = 0; c < int(curves.size()); ++c)
    for (std::size_t k = 0; k + 1 < curves[c].size(); ++k)
      if (curves[c][k] != curves[c][k + 1]) segs.push_back({c, curves[c][k], curves[c][k + 1], {}});

  // Crossings, by a sweep over x.
  std::vector<int> order(segs.size());
  std::iota(order.begin(), order.end(), 0);
  auto xlo = [&](int s) { return std::min(segs[s].a[0], segs[s].b[0]); };
  auto xhi = [&](int s) { return std::max(segs[s].a[0], segs[s].b[0]); };
  std::sort(order.begin(), order.end(), [&](int p, int q) { return xlo(p) < xlo(q); });
  for (std::size_t i = 0; i < order.size(); ++i) {
    Seg& s = segs[order[i]];
    const double hx = xhi(order[i]);
    for (std::size_t j = i + 1; j < order.size() && xlo(order[j]) <= hx; ++j) {
      Seg& r = segs[order[j]];
      if (std::max(r.a[1], r.b[1]) < std::min(s.a[1], s.b[1]) || std::min(r.a[1], r.b[1]) > std::max(s.a[1], s.b[1]))
        continue;
      if (auto h = segment_crossing(s.a, s.b, r.a, r.b)) {
        s.cuts.push_back({h->t, h->p});
        r.cuts.push_back({h->u, h->p});
      }
    }
  }

  // Nodes and edges.
  Snapper snapper{snap, {}, {}};
  std::map<std::pair<int, int>, int> edge_of;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> edge_curve;
  for (Seg& s : segs) {
    s.cuts.push_back({0.0, s.a});
    s.cuts.push_back({1.0, s.b});
    std::sort(s.cuts.begin(), s.cuts.end(), [](auto& p, auto& q) { return p.first < q.first; });
    int prev = -1;
    for (auto& [t, p] : s.cuts) {
      const int id = snapper.find_or_add(p);
      if (prev >= 0 && id != prev) {
        const auto key = std::minmax(prev, id);
        if (!edge_of.count(key)) {
          edge_of[key] = int(edges.size());
          edges.push_back({prev, id});
          edge_curve.push_back(s.curve);
        }
      }
      prev = id;
    }
  }
  const auto& nodes = snapper.nodes;
  const int nn = int(nodes.size());

  // Half-edges 2e: edges[e][0] -> edges[e][1], 2e+1 the twin; outgoing lists sorted by angle.
  const int nh = 2 * int(edges.size());
  auto origin = [&](int h) { return edges[h / 2][h % 2]; };
  auto dest = [&](int h) { return edges[h / 2][1 - h % 2]; };
  std::vector<std::vector<int>> out(nn);
  for (int h = 0; h < nh; ++h) out[origin(h)].push_back(h);
  std::vector<int> pos(nh);
  for (int v = 0; v < nn; ++v) {
    auto angle = [&](int h) {
      const P2& a = nodes[origin(h)];
      const P2& b = nodes[dest(h)];
      return std::atan2(b[1] - a[1], b[0] - a[0]);
    };
    std::sort(out[v].begin(), out[v].end(), [&](int p, int q) { return angle(p) < angle(q); });
    for (int k = 0; k < int(out[v].size()); ++k) pos[out[v][k]] = k;
  }
  // The face on the left of h continues with the first edge clockwise from the twin.
  auto next = [&](int h) {
    const int v = dest(h), t = h ^ 1;
    const int deg = int(out[v].size());
    return out[v][(pos[t] - 1 + deg) % deg];
  };

  std::vector<int> parent(nn);
  std::iota(parent.begin(), parent.end(), 0);
  for (auto& e : edges) parent[find_root(parent, e[0])] = find_root(parent, e[1]);

  struct Cycle {
    Polyline poly;
    std::vector<int> curve;
    double area;
    int component;
  };
  std::vector<Cycle> cycles;
  std::vector<char> seen(nh, 0);
  for (int h0 = 0; h0 < nh; ++h0) {
    if (seen[h0]) continue;
    Cycle c;
    int h = h0;
    do {
      seen[h] = 1;
      c.poly.push_back(nodes[origin(h)]);
      c.curve.push_back(edge_curve[h / 2]);
      h = next(h);
    } while (h != h0 && !seen[h]);
    c.area = signed_area(c.poly);
    c.component = find_root(parent, origin(h0));
    cycles.push_back(std::move(c));
  }

  std::vector<Face> faces;
  std::vector<int> face_component;
  const double tiny = snap * snap;
  for (const Cycle& c : cycles) {
    if (c.area <= tiny) continue;
    Face f;
    f.polygon = c.poly;
    f.edge_curve = c.curve;
    f.area = c.area;
    std::set<int> cs(c.curve.begin(), c.curve.end());
    f.curves.assign(cs.begin(), cs.end());
    faces.push_back(std::move(f));
    face_component.push_back(c.component);
  }
  // An outer boundary of one component inside a face of another is a hole of the smallest such face.
  for (const Cycle& c : cycles) {
    if (c.area > tiny || -c.area <= tiny) continue;
    int best = -1;
    for (int k = 0; k < int(faces.size()); ++k)
      if (face_component[k] != c.component && point_in_polygon(faces[k].polygon, c.poly[0]) &&
          (best < 0 || faces[k].area < faces[best].area))
        best = k;
    if (best < 0) continue;
    faces[best].holes.push_back(c.poly);
    faces[best].area += c.area;
  }
  return faces;
}

std::optional<P2> interior_point(const Face& f) {
  const Polyline& p = f.polygon;
  const std::size_t n = p.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto len = [&](std::size_t k) {
    const P2& a = p[k];
    const P2& b = p[(k + 1) % n];
    return std::hypot(b[0] - a[0], b[1] - a[1]);
  };
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return len(a) > len(b); });
  auto inside = [&](const P2& q) {
    if (!point_in_polygon(p, q)) return false;
    for (const Polyline& h : f.holes)
      if (point_in_polygon(h, q)) return false;
    return true;
  };
  for (std::size_t k : order) {
    const P2& a = p[k];
    const P2& b = p[(k + 1) % n];
    const double l = len(k);
    if (l == 0.0) continue;
    const P2 m{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
    const P2 nrm{-(b[1] - a[1]) / l, (b[0] - a[0]) / l};  // left of a -> b: inside a CCW polygon
    for (double d : {0.3 * l, 0.1 * l, 0.03 * l, 0.01 * l}) {
      const P2 q{m[0] + d * nrm[0], m[1] + d * nrm[1]};
      if (!inside(q)) continue;
      // Keep away from the other edges as far as from this one.
      double dmin = 1e300;
      for (std::size_t e = 0; e < n; ++e) dmin = std::min(dmin, distance_to_segment(q, p[e], p[(e + 1) % n]));
      if (dmin >= 0.5 * d) return q;
    }
  }
  return std::nullopt;
}

}  // namespace catena::workspace
