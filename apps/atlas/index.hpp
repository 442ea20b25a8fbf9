// What an atlas adds up to, from the slices' files alone (so that it is the same whoever ran
// them): the index (one row per slice: parameters, hash, status, areas, certified status, counts,
// time), the stacks (the slices that differ only in z) with their area against z and the volume
// between them, and each stack's borders in 3-D as a PLY file.
#pragma once

#include <filesystem>
#include <string>

#include "atlas/spec.hpp"

namespace catena::app::atlas {

struct Index {
  std::string json, csv;  // DIR/index.json, DIR/index.csv
  std::vector<std::pair<std::string, std::string>> ply;  // DIR/stacks/<name>, content
  bool all_done = true;
};

Index build_index(const std::filesystem::path& dir, const Spec& spec);

}  // namespace catena::app::atlas
