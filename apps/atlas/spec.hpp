// The SPEC of `catena atlas` (docs/atlas.md): the robots and the grid of slices, read and checked,
// expanded into one job per slice in a fixed order (robot, cables, orientation, L_max, h, T, z: z
// innermost, so that the slices of one stack are neighbours). Bad input is an InputError of one line.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <filesystem>
#include <string>
#include <vector>

#include "catena/report/names.hpp"
#include "catena/workspace/tracer.hpp"

namespace catena::app::atlas {

// One slice: what the child `catena trace` is asked (every value explicit, none left to the robot
// file), and the hash of its inputs that names its files.
struct SliceJob {
  int index = 0;             // in the SPEC's order
  std::string robot;         // as the SPEC names it
  std::string robot_name;    // the robot file's "name"
  std::filesystem::path robot_file;
  double z = 0.0, T = 0.0, start_x = 0.0, start_y = 0.0, step = 0.25;
  double L_max = 0.0, h = 0.0;  // when has_L_max, has_h
  bool has_L_max = false, has_h = false;
  std::optional<std::array<double, 3>> rpy_deg;  // roll, pitch, yaw [deg]; none: the robot file's
  workspace::CableModel model = workspace::CableModel::sagging;
  bool certified = true;
  std::string hash;          // 16 hex digits
  std::string stack;         // the slice's parameters but z: the slices of one 3-D stack share it
};

struct Spec {
  std::vector<SliceJob> slices;
  double timeout = 3600.0;   // seconds per slice (trace and verify)
  bool verify = true;        // `catena verify` each certified report
};

// Reads SPEC (a robot named in it resolves as `catena trace` does). A slice whose start pose the
// robot cannot hold is kept: it fails when run, with the tracer's reason.
Spec read_spec(const std::filesystem::path& path);

// The arguments of the child `catena trace` for a slice, but for -o.
std::vector<std::string> trace_args(const SliceJob& s);

// A number as messages and labels show it (%g).
std::string shown(double v);

// This build's version, compiled in (apps/CMakeLists.txt).
const char* version();

}  // namespace catena::app::atlas
