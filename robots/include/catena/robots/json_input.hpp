// Reading the JSON that users give catena (robot files, reports), so that no input can crash it
// or be read in a way the user did not write.
//
//   read_input_file(path, max_bytes)  the bytes of a regular file; a directory, a device, a FIFO
//                                     or a file above max_bytes is refused (never blocks, never
//                                     reads without end).
//   parse_json(text, max_depth)       one JSON document. Besides syntax errors it refuses
//                                     nesting deeper than max_depth (a deep document would
//                                     overflow the stack of the recursive copies nlohmann's
//                                     values make) and a key given twice in one object (which
//                                     nlohmann would otherwise resolve silently, the last one
//                                     winning).
// Both throw InputFileError with one line naming the problem.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace catena::io {

struct InputFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Robot files and reports nest at most 6 levels.
inline constexpr int kMaxJsonDepth = 64;

std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes);

// `text` fit for a one-line message: control characters (a newline in a key, say) as \xNN.
std::string printable(std::string_view text);

nlohmann::json parse_json(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace catena::io
