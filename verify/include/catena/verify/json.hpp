// The JSON forms of verify's results: what `catena verify -o` and `catena compare -o` write.
#pragma once

#include <nlohmann/json.hpp>

#include "catena/verify/compare.hpp"
#include "catena/verify/verify.hpp"

namespace catena::verify {

// {"summary": {"items", "certified", "not_certified", "by_kind", ...}, "items": [...]}
nlohmann::json to_json(const VerificationResult& r);
// {"matched": [...], "only_a", "only_b", "areas", "counts", ...}
nlohmann::json to_json(const Comparison& c);

}  // namespace catena::verify
