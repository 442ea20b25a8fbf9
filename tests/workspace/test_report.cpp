// The report's JSON round-trips, and tampered or malformed reports are rejected.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "catena/report/report.hpp"

using namespace catena::workspace;

namespace {

Report sample() {
  Report r;
  r.robot = "R";
  r.cables = 6;
  r.slice.z = 2;
  r.slice.T = 505;
  r.slice.start_x = 2;
  r.slice.start_y = 8;
  r.anchors.assign(6, {1, 2, 3});
  Arc a;
  a.id = 0;
  a.kind = ConstraintKind::tension;
  a.leading = {{ConstraintKind::tension, 4}};
  a.start = "extremal x+";
  a.stop_forward = {StopKind::end_point};
  a.stop_backward = {StopKind::closed};
  Vertex v;
  v.x = 1.5;
  v.y = -2.25;
  v.q.assign(18, 0.125);
  v.certified = true;
  v.residual = 1e-15;
  a.vertices = {v, v};
  a.vertices[0].hausdorff = 0.0125;
  r.arcs.push_back(a);
  EndPoint e;
  e.leading = {{ConstraintKind::tension, 4}, {ConstraintKind::length, 5}};
  e.q.assign(18, 1.0);
  r.end_points.push_back(e);
  Region g;
  g.polygon = {{0, 0}, {1, 0}, {0, 1}};
  g.area = 0.5;
  r.regions.push_back(g);
  r.timings["total"] = 0.5;
  r.counts["arcs"] = 1;
  return r;
}

}  // namespace

TEST(Report, RoundTrip) {
  const Report r = sample();
  const std::string text = to_json_text(r);
  const Report s = report_from_json_text(text);
  EXPECT_EQ(to_json_text(s), text);
  ASSERT_EQ(s.arcs.size(), 1u);
  EXPECT_EQ(s.arcs[0].cables(), std::vector<int>{4});
  EXPECT_TRUE(s.arcs[0].vertices[0].certified);
  EXPECT_EQ(s.arcs[0].vertices[0].x, 1.5);
  EXPECT_EQ(s.arcs[0].vertices[0].hausdorff, 0.0125);
  EXPECT_EQ(s.arcs[0].vertices[1].hausdorff, 0.0);
  EXPECT_EQ(s.end_points[0].leading[1].kind, ConstraintKind::length);
}

TEST(Report, RejectsTampering) {
  const std::string good = to_json_text(sample());
  auto tampered = [&](auto change) {
    nlohmann::json j = nlohmann::json::parse(good);
    change(j);
    return j.dump();
  };
  EXPECT_NO_THROW(report_from_json_text(tampered([](nlohmann::json&) {})));
  EXPECT_THROW(report_from_json_text(good.substr(0, good.size() / 2)), std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j["schema"] = "other/1"; })), std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j["arcs"][0]["kind"] = "magic"; })), std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j["arcs"][0]["leading"][0] = 5; })), std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j["arcs"][0]["vertices"][0]["certified"] = 1; })),
               std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j["arcs"][0]["vertices"][1]["q"].erase(0); })),
               std::runtime_error);
  EXPECT_THROW(report_from_json_text(tampered([](auto& j) { j.erase("regions"); })), std::runtime_error);
}

TEST(Report, CsvHasOneRowPerVertex) {
  const std::string csv = polylines_csv(sample());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("0,0,tension,4,1,1.5,-2.25,1"), std::string::npos);
}

// The strict schema (report/src/report_schema.cpp): each refusal names the field.
TEST(Report, StrictSchemaNamesTheField) {
  const std::string good = to_json_text(sample());
  auto refused = [&](auto change, const std::string& part) {
    nlohmann::json j = nlohmann::json::parse(good);
    change(j);
    try {
      report_from_json_text(j.dump());
      ADD_FAILURE() << "accepted; expected: " << part;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(part), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  refused([](auto& j) { j["arcs"][0]["vertices"][0]["q"].push_back(1.0); },
          "field 'arcs[0].vertices[0].q': 19 numbers, expected 18 (3n)");
  refused([](auto& j) { j["slice"]["L_max"] = -5; }, "field 'slice.L_max': must lie in");
  refused([](auto& j) { j["slice"]["T"] = 1e300; }, "field 'slice.T': must lie in");
  refused([](auto& j) { j["slice"]["orientation"].push_back(0.0); }, "field 'slice.orientation': 10 numbers, expected 9");
  refused([](auto& j) { j["arcs"][0]["colour"] = "red"; }, "field 'arcs[0].colour': unknown field");
  refused([](auto& j) { j["slice"]["zz"] = 1; }, "field 'slice.zz': unknown field");
  refused([](auto& j) { j.erase("union_area"); }, "field 'union_area': missing");
  refused([](auto& j) { j["anchors"].push_back({0, 0, 9}); }, "field 'anchors': 7 points for 6 cables");
  refused([](auto& j) { j["cables"] = 1000000; }, "field 'cables': must lie in 6..64");
  refused([](auto& j) { j["arcs"][0]["stop"].push_back("closed"); }, "field 'arcs[0].stop': must be [forward, backward]");
  refused([](auto& j) { j["end_points"][0]["leading"].push_back({{"kind", "tension"}, {"cable", 1}}); },
          "field 'end_points[0].leading': 3 constraints, expected 2 (n - 4)");
  refused([](auto& j) { j["end_points"][0]["leading"][0]["cable"] = 7; }, "field 'end_points[0].leading[0].cable': must lie in 1..6");
  refused([](auto& j) { j["arcs"].push_back(j["arcs"][0]); }, "field 'arcs[1].id': repeats an earlier id");
  refused([](auto& j) { j["regions"][0]["polygon"][1] = {1, 2, 3}; }, "field 'regions[0].polygon[1]': 3 numbers, expected 2");
  refused([](auto& j) { j["arcs"][0]["vertices"][0]["x"] = 1e9; }, "field 'arcs[0].vertices[0].x': must lie in");
  refused([](auto& j) { j["counts"]["arcs"] = 1.5; }, "field 'counts.arcs': must be an integer");
  refused([](auto& j) { j["arcs"][0]["vertices"][0]["hausdorff"] = -1e-3; }, "field 'arcs[0].vertices[0].hausdorff': must lie in");
  refused([](auto& j) { j["arcs"][0]["vertices"][1]["hausdorff"] = 1e-3; },
          "field 'arcs[0].vertices[1].hausdorff': the last vertex starts no piece");
  refused([](auto& j) { j["arcs"][0]["stop"][0] = "stuck"; }, "field 'arcs[0].stop[0]': 'stuck' is not one of end-point,");
  refused([](auto& j) { j["arcs"][0]["stop"][1] = "cable 7 at T"; }, "field 'arcs[0].stop[1]': 'cable 7 at T' is not one of");
  refused([](auto& j) { j["arcs"][0]["border"] = "inner"; }, "field 'arcs[0].border': 'inner' is not one of none, outer,");
  refused([](auto& j) { j["slice"]["model"] = "elastic"; }, "field 'slice.model': 'elastic' is not one of sagging, ideal");
  // And the JSON itself: nesting and repeated keys.
  std::string deep = good;
  deep.insert(deep.rfind('}'), ", \"x\": " + std::string(100, '[') + std::string(100, ']'));
  EXPECT_THROW(report_from_json_text(deep), std::runtime_error);
  std::string twice = good;
  twice.insert(1, "\"robot\": \"S\",");
  try {
    report_from_json_text(twice);
    ADD_FAILURE() << "a repeated key was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("JSON key 'robot' given twice"), std::string::npos) << e.what();
  }
}

// Each closed set of names: every value goes to its word and back; a word outside the set is none.
template <class E>
void round_trips() {
  for (const auto& [e, w] : Names<E>::words) {
    EXPECT_EQ(to_string(e), w);
    EXPECT_EQ(parse_name<E>(w), e) << w;
  }
  EXPECT_FALSE(parse_name<E>("")) << word_list<E>();
  EXPECT_FALSE(parse_name<E>(std::string(Names<E>::words[0].second) + " ")) << word_list<E>();
}

TEST(ReportNames, EveryWordRoundTrips) {
  round_trips<CableModel>();
  round_trips<TensionForm>();
  round_trips<ConstraintKind>();
  round_trips<StopKind>();
  round_trips<BorderRole>();
  round_trips<Direction>();
  round_trips<ProbeStop>();
  EXPECT_EQ(to_string(BorderRole::unclassified), "");
  EXPECT_FALSE(parse_name<BorderRole>(""));
}

TEST(ReportNames, StopsOfStationaryPiecesNameTheirCableAndArc) {
  const Stop plain{StopKind::cable_at_T, 3}, split{StopKind::cable_at_T, 3, 12}, untraced{StopKind::cable_at_T, 8, -1, true};
  EXPECT_EQ(to_string(plain), "cable 3 at T");
  EXPECT_EQ(to_string(split), "cable 3 at T, split of arc 12");
  EXPECT_EQ(to_string(untraced), "cable 8 at T, untraced arc");
  for (const Stop& s : {plain, split, untraced, Stop{StopKind::end_point}, Stop{StopKind::multiplier}})
    EXPECT_EQ(parse_name<Stop>(to_string(s)), s) << to_string(s);
  for (const char* bad : {"cable 0 at T", "cable 03 at T", "cable at T", "cable 3 at T,", "cable 3 at T, split of arc",
                          "cable 3 at T, split of arc x", "cable 3 at T, untraced", "cable -1 at T", "cable 3 at L",
                          "cable 1234567890 at T"})
    EXPECT_FALSE(parse_name<Stop>(bad)) << bad;
}
