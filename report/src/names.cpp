#include "catena/report/names.hpp"

namespace catena::workspace {

std::string to_string(const Stop& v) {
  if (v.kind != StopKind::cable_at_T) return to_string(v.kind);
  const std::string at = "cable " + std::to_string(v.cable) + " at T";
  return v.arc >= 0 ? at + ", split of arc " + std::to_string(v.arc) : v.untraced ? at + ", untraced arc" : at;
}

namespace {

// A decimal without sign or leading zero, below 10^9 (the ids and cables of a report).
std::optional<int> count(std::string_view digits) {
  if (digits.empty() || digits.size() > 9 || (digits[0] == '0' && digits.size() > 1)) return std::nullopt;
  int v = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    v = 10 * v + (c - '0');
  }
  return v;
}

}  // namespace

template <>
std::optional<Stop> parse_name<Stop>(std::string_view s) {
  if (const auto k = parse_name<StopKind>(s)) return Stop{*k};
  // "cable C at T", then ", split of arc A" or ", untraced arc"
  constexpr std::string_view head = "cable ", at = " at T", split = ", split of arc ", untraced = ", untraced arc";
  if (!s.starts_with(head)) return std::nullopt;
  s.remove_prefix(head.size());
  const std::size_t end = s.find(at);
  const auto cable = count(s.substr(0, end));
  if (end == std::string_view::npos || !cable || *cable == 0) return std::nullopt;
  Stop stop{StopKind::cable_at_T, *cable};
  s.remove_prefix(end + at.size());
  if (s == untraced) {
    stop.untraced = true;
  } else if (s.starts_with(split)) {
    const auto arc = count(s.substr(split.size()));
    if (!arc) return std::nullopt;
    stop.arc = *arc;
  } else if (!s.empty()) {
    return std::nullopt;
  }
  return stop;
}

}  // namespace catena::workspace
