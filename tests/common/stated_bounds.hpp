// Reports built by a test hold no Hausdorff statements: the tracer's verify pass makes them
// (verify/certify.hpp). These tests are about the proofs of the items, so each piece states a
// generous 1 m; tests/verify/test_verify_whole.cpp tests the statements themselves.
#pragma once

#include "catena/report/report.hpp"

inline void state_pieces(catena::workspace::Arc& a, double h = 1.0) {
  for (std::size_t k = 0; k + 1 < a.vertices.size(); ++k) a.vertices[k].hausdorff = h;
}
