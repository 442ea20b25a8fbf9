// One slice of an atlas: its files, running it, and what a rerun finds of it.
//
// The trace and the verify of a slice run as child processes of this very binary (`catena trace`,
// `catena verify`), so that a slice that crashes or outruns the SPEC's timeout is killed and
// recorded without taking the atlas down. Files, in DIR/slices/<first two digits of the hash>/:
//   <hash>.report.json, <hash>.report.csv   the trace (docs/report.md)
//   <hash>.verify.json                      its verify, when the SPEC asks for one
//   <hash>.slice.json                       the outcome, written last: the slice is recorded only
//                                           once every file it names is in place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "atlas/spec.hpp"

namespace catena::app::atlas {

enum class SliceStatus { done, failed, timeout };

struct Outcome {
  SliceStatus status = SliceStatus::failed;
  std::string reason;                  // empty when done
  double trace_s = 0.0, verify_s = 0.0;  // wall-clock seconds of the children
};

struct SlicePaths {
  std::filesystem::path report, csv, verify, outcome;
};
SlicePaths slice_paths(const std::filesystem::path& dir, const SliceJob& s);

// The outcome file of the slice as it is, whatever its status; nothing when missing or unreadable.
std::optional<Outcome> read_outcome(const std::filesystem::path& dir, const SliceJob& s);

// The outcome of an earlier run, when it is worth keeping: done with every file present and
// readable, or failed (a refusal or a crash: it would fail again) unless retry_failed. A timeout,
// a missing or corrupt file: nothing, the slice is run again.
std::optional<Outcome> recorded(const std::filesystem::path& dir, const SliceJob& s, const Spec& spec,
                                bool retry_failed);

// Runs the slice's children (exe: this binary) within spec.timeout and records the outcome.
Outcome run_slice(const std::filesystem::path& exe, const std::filesystem::path& dir, const SliceJob& s,
                  const Spec& spec);

}  // namespace catena::app::atlas

// The status's word in the outcome file and the index (workspace::to_string, parse_name).
template <>
struct catena::workspace::Names<catena::app::atlas::SliceStatus> {
  using S = catena::app::atlas::SliceStatus;
  static constexpr Words<S, 3> words{{{S::done, "done"}, {S::failed, "failed"}, {S::timeout, "timeout"}}};
};
