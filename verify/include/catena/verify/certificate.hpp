// What `slice.certified: true` claims, proven: every item of the report (verify_report, verify.hpp)
// and the report as a whole (verify_whole, verify/src/whole_*.cpp). `catena verify` and the
// tracer's own certification run verify_certificate.
//
// The claims of the report as a whole, one item each, given the items' results:
//   topology   (per arc and per end-point) the border is closed: each arc end is an end-point
//              naming the arc and holding its leading constraints, a closure, a fold end of a
//              singular curve or, n > 6, the start of the piece that continues it; each
//              end-point joins the arcs it names; consecutive pieces that are graphs over the
//              same coordinate advance the same way in it (the vertices are in order);
//   region     (per region) every polygon edge, holes included, lies within h + 2e-7 m of one
//              certified piece of an arc the region lists (h: the piece's Hausdorff bound), the
//              outer loop turns counter-clockwise, the holes clockwise, the loops are simple
//              and apart with the holes inside the outer loop, and the area is the polygon's
//              minus its holes' (to 1e-9 relative);
//   regions    every border arc (6 cables: every arc but singular curves; n > 6: `outer` arcs)
//              has a region's polygon along it; union_area lies between the largest region's
//              area and the sum; a report without regions claims no area (union_area 0);
//   branches   6 sagging cables: the start pose's certified IK enumeration, recomputed, has no
//              undecided box, the report's counts of start solutions match it, and every item is
//              on one of its branches; otherwise (ideal cables, n > 6) branch 0 only.
#pragma once

#include <vector>

#include "catena/verify/verify.hpp"

namespace catena::verify {

// Every item, then the report as a whole. Throws InputError.
VerificationResult verify_certificate(const workspace::Report& report, const VerifyOptions& options = {});

// The claims of the report as a whole, given the results of its items.
std::vector<ItemResult> verify_whole(const workspace::Report& report, const Robot& robot,
                                     const std::vector<ItemResult>& items, const VerifyOptions& options = {});

// Adds items to a result, with their counts.
void append(VerificationResult& result, std::vector<ItemResult> items);

}  // namespace catena::verify
