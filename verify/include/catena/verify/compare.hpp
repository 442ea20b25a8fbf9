// catena compare A.json B.json: what differs between two workspace reports (a --float trace
// against a certified one, a sagging slice against the ideal one).
//
//   compare_reports(a, b) -> Comparison
//     Arcs are matched by (branch, leading constraints); several arcs with one key are paired
//     greedily by distance. For each pair the Hausdorff distance between the two polylines,
//     sampled at the vertices and segment midpoints of each against the segments of the other
//     (a lower bound of the exact distance, within half the longest segment). Arcs and branches
//     found in one report only, areas (per branch and of the union) and counts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "catena/report/report.hpp"

namespace catena::verify {

struct ArcMatch {
  std::string key;  // "branch 0 tension 4"
  int arc_a = -1, arc_b = -1;
  double hausdorff = 0.0;  // [m]
  int vertices_a = 0, vertices_b = 0;
};

struct Comparison {
  std::vector<ArcMatch> matched;
  std::vector<std::pair<std::string, int>> only_a, only_b;  // (key, arc id)
  std::vector<int> branches_only_a, branches_only_b;
  double area_a = 0.0, area_b = 0.0;  // union areas [m^2]
  std::vector<std::tuple<int, double, double>> branch_area;  // (branch, area a, area b)
  std::vector<std::tuple<std::string, long, long>> counts;   // (name, a, b)
  double max_hausdorff = 0.0;
};

// Hausdorff distance between two polylines (sampled as above).
double polyline_hausdorff(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b);

Comparison compare_reports(const workspace::Report& a, const workspace::Report& b);

}  // namespace catena::verify
