// What the strict readers of a report (report.cpp, report_schema.cpp) and of a paving
// (paving.cpp, paving_schema.cpp) share: the checks of one JSON value against its field's type and
// bounds, each failing with one line naming the field; the checks of the parts both documents
// hold (the slice; timings, counts and notes); the slice's JSON form and the reading of a word.
#pragma once

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "catena/report/names.hpp"
#include "catena/robots/json_input.hpp"

namespace catena::workspace {

constexpr double kMaxCoordinate = 1e4;    // [m], as robot files
constexpr double kMaxUnknown = 1e12;      // forces [N], lengths [m], kernel and multiplier entries

inline std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

class Schema {
 public:
  // `document` names what is read in the messages: "<document> does not follow the schema: ...".
  explicit Schema(std::string document = "report") : document_(std::move(document)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(document_ + " does not follow the schema: field '" + io::printable(field) + "': " +
                             io::printable(what));
  }

  // Exactly these keys (those in `optional` may be missing).
  void fields(const nlohmann::json& obj, const std::string& where, const std::set<std::string>& required,
              const std::set<std::string>& optional = {}) const {
    if (!obj.is_object()) fail(where, "must be an object");
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!required.count(it.key()) && !optional.count(it.key())) fail(join(where, it.key()), "unknown field");
    for (const std::string& r : required)
      if (!obj.contains(r)) fail(join(where, r), "missing");
  }

  double number(const nlohmann::json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_number()) fail(field, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || !(x >= lo && x <= hi))
      fail(field, "must lie in [" + number_text(lo) + ", " + number_text(hi) + "] (got " + number_text(x) + ")");
    return x;
  }
  // A number in (0, hi]: a length, a radius.
  double positive(const nlohmann::json& v, const std::string& field, double hi) const {
    const double x = number(v, field, 0.0, hi);
    if (!(x > 0.0)) fail(field, "must be positive");
    return x;
  }
  // A number, or null for a value the tracer could not compute (NaN).
  void number_or_null(const nlohmann::json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_null()) number(v, field, lo, hi);
  }
  long integer(const nlohmann::json& v, const std::string& field, long lo, long hi) const {
    if (!v.is_number_integer()) fail(field, "must be an integer");
    const long x = v.get<long>();
    if (x < lo || x > hi) fail(field, "must lie in " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " + std::to_string(x) + ")");
    return x;
  }
  void boolean(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_boolean()) fail(field, "must be true or false");
  }
  std::string text(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "must be a string");
    return v.get<std::string>();
  }
  // A word of the closed set E (names.hpp).
  template <class E>
  E name(const nlohmann::json& v, const std::string& field) const {
    const std::string s = text(v, field);
    const std::optional<E> e = parse_name<E>(s);
    if (!e) fail(field, "'" + s + "' is not one of " + word_list<E>());
    return *e;
  }
  // Why an arc stopped: a StopKind's word, or "cable <1..n> at T".
  Stop stop(const nlohmann::json& v, const std::string& field, int n) const {
    const std::string s = text(v, field);
    const std::optional<Stop> e = parse_name<Stop>(s);
    if (!e || (e->kind == StopKind::cable_at_T && e->cable > n))
      fail(field, "'" + s + "' is not one of " + word_list<StopKind>() + ", cable <1.." + std::to_string(n) + "> at T");
    return *e;
  }
  const nlohmann::json& array(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "must be an array");
    return v;
  }
  // An array of exactly `size` numbers within [lo, hi] (`nulls`: null allowed for NaN). The name
  // of an entry is made only when it fails: a paving holds millions of numbers.
  void numbers(const nlohmann::json& v, const std::string& field, std::size_t size, double lo, double hi,
               bool nulls = false) const {
    array(v, field);
    if (v.size() != size) fail(field, std::to_string(v.size()) + " numbers, expected " + std::to_string(size));
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (nulls && v[k].is_null()) continue;
      if (v[k].is_number()) {
        const double x = v[k].get<double>();
        if (std::isfinite(x) && x >= lo && x <= hi) continue;
      }
      number(v[k], item(field, k), lo, hi);  // fails, naming the entry
    }
  }
  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static std::string item(const std::string& a, std::size_t k) { return a + "[" + std::to_string(k) + "]"; }

 private:
  std::string document_;
};

// The value named by the JSON word j, or the error "<where>unknown <what> '<word>'".
template <class E>
E get_name(const nlohmann::json& j, const std::string& what, const std::string& where = "") {
  const std::string s = j.get<std::string>();
  if (const auto v = parse_name<E>(s)) return *v;
  throw std::runtime_error(where + "unknown " + what + " '" + s + "'");
}

// The slice object of a report or a paving (docs/report.md), at `field`.
void check_slice(const Schema& s, const nlohmann::json& slice, const std::string& field);
// The top-level "anchors" of a report or a paving: n points.
void check_anchors(const Schema& s, const nlohmann::json& anchors, int n);
// The top-level "timings" (seconds), "counts" and "notes" of a report or a paving.
void check_timings_counts_notes(const Schema& s, const nlohmann::json& j);

// The slice's JSON form (report.cpp), found by argument-dependent lookup.
struct Slice;
void to_json(nlohmann::json& j, const Slice& v);
void from_json(const nlohmann::json& j, Slice& v);

}  // namespace catena::workspace
