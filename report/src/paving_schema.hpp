// The strict reading of a paving's JSON (paving_schema.cpp): the document's fields, then what the
// paving claims as a whole.
#pragma once

#include <nlohmann/json.hpp>

#include "catena/report/paving.hpp"

namespace catena::workspace {

constexpr const char* kPavingSchema = "catena-paving/1";

// Throws std::runtime_error, one line naming the field, when `j` is not a paving of the schema:
// an unknown or missing field, a wrong type, a number out of bounds or not finite, an array of
// the wrong length, a certificate of the wrong shape.
void check_paving_schema(const nlohmann::json& j);

// Throws std::runtime_error, one line naming the field, when the cells of `p` (read from a
// document check_paving_schema accepted) do not tile its window or its areas are not their sums.
void check_paving_claims(const Paving& p);

}  // namespace catena::workspace
