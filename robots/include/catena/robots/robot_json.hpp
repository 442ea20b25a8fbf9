// A robot from a parsed robot file (robot.hpp's load_robot reads one from disk).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "catena/robots/robot.hpp"

namespace catena {

// Every field is validated (docs/robot-file.md); `file` only names the document in the one-line
// RobotFileError.
Robot robot_from_json(const nlohmann::json& doc, const std::filesystem::path& file);

}  // namespace catena
