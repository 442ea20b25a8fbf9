// Private: the crossings of border arcs for n > 6 cables (paper IV-C: "an interior criss-crossed by
// arcs", Fig. 8). An arc of triplet {j1, j2, j3} is the border of the sheet of IK solutions where
// those three cables reach T; where it crosses the arc of another triplet, the pose M carries two
// different IK solutions, one on each arc. M is a zero of the square system
//
//   CrossingSystem<n>  (robots/crossing_system.hpp) u = (qa, qb, x, y), 6n + 2 unknowns (50 for
//                      n = 8): two IK solutions at one pose, each on its arc's leading constraints.
//
// list_redundant_crossings: every intersection of two arc polylines (or of an arc with itself,
// away from its shared vertices) is refined by Newton on this system and certified by the
// Kantorovich test (rows balanced as the tracer's vertices are); the result is appended to
// rep.crossings. Intersections where both arcs carry the same IK solution (shared end-points, the
// vertex where an arc was split, a point where two triplets share a border point) are not
// crossings of different solutions and are not listed. Intersections whose refinement finds no
// crossing on both arcs are undecided: not listed as crossings (there is no solution to prove),
// but named in the notes and counted (counts["crossing_hits_undecided"]). On COGIRO they are
// the chords of near-parallel arcs a fraction of a millimetre apart.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/crossing_system.hpp"
#include "catena/robots/model.hpp"
#include "trace_setup.hpp"

namespace catena::workspace::detail {

struct RedundantCrossingOptions {
  double z = 0.0;          // the slice's altitude
  bool certify = true;     // run the Kantorovich test on each refined crossing
  // A refined crossing belongs to an arc when its pose is within this distance of the arc's
  // polyline [m] (the chords of a 0.25 m step are a few millimetres off the true curve).
  double on_arc = 0.02;
  std::function<void(const std::string& stage, const std::string& message)> progress;
};

// What the listing met, per polyline intersection examined.
struct RedundantCrossingStats {
  long hits = 0;            // intersections of two polylines (or of one with itself)
  long same_solution = 0;   // both arcs with the same IK solution there: not a crossing
  long joined = 0;          // ... of which Newton joined the two solutions (named in the notes)
  long listed = 0;          // appended to rep.crossings
  long solved = 0, certified = 0;
  long unsolved = 0;        // no crossing on both arcs found: undecided, in the notes
  long duplicates = 0;      // refined to a crossing already listed
  long off_arcs = 0;        // refined to a zero of the system that is not on both arcs' traced parts
  long skipped_arcs = 0;    // arcs with < 2 vertices or without n - 5 constraints of the slice
  long tests = 0;           // Kantorovich tests
  double seconds = 0.0;
};

// Lists the crossings of the arcs of `rep` (8 cables), appends them to
// rep.crossings (ids continue rep.crossings), sets rep.counts["crossings"],
// counts["crossings_certified"], counts["crossing_hits"], counts["crossing_hits_undecided"],
// timings["crossings"] and adds notes (the figures; the undecided intersections by name).
// `cons` are the slice's constraints (border_constraints): an arc's `leading` names them.
// Throws std::invalid_argument for another cable count.
RedundantCrossingStats list_redundant_crossings(const CdprModel& model, const std::vector<Constraint>& cons,
                                                const RedundantCrossingOptions& opt, Report& rep);

}  // namespace catena::workspace::detail
