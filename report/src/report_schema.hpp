// The strict schema of a workspace report's JSON (report_schema.cpp).
#pragma once

#include <nlohmann/json.hpp>

namespace catena::workspace {

// Throws std::runtime_error, one line naming the field, when `j` is not a report of the schema:
// an unknown or missing field, an array of the wrong length, a number out of bounds, an id given
// twice or a reference to none.
void check_report_schema(const nlohmann::json& j);

}  // namespace catena::workspace
