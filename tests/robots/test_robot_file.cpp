// The robot-file loader: the shipped files load with the right units, and every rejection rule
// gives one line naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "catena/robots/robot.hpp"
#include "catena/robots/robot_json.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kDir = fs::path(CATENA_SOURCE_DIR) / "robots";

json marionet() {
  std::ifstream in(kDir / "marionet-crane.json");
  return json::parse(in);
}

TEST(RobotFile, ShippedFilesLoadInSiUnits) {
  const catena::Robot m = catena::load_robot(kDir / "marionet-crane.json");
  EXPECT_EQ(m.n(), 6);
  EXPECT_DOUBLE_EQ(m.A[0].x(), -3.259);
  EXPECT_DOUBLE_EQ(m.b[2].z(), -0.07);
  EXPECT_DOUBLE_EQ(m.slice.z, 2.0);
  EXPECT_DOUBLE_EQ(m.slice.start.y(), 8.0);
  EXPECT_TRUE(std::isinf(m.slice.L_max));  // the paper's default slice has no length limit
  EXPECT_TRUE(std::isinf(m.slice.h_min));
  EXPECT_NEAR(m.cables[0].A0, M_PI * 1e-6, 1e-18);
  EXPECT_DOUBLE_EQ(m.w(0), 0.79 * 9.81);
  EXPECT_DOUBLE_EQ(m.tension_limit, 505.0);
  EXPECT_TRUE(m.sources.contains("cable"));
  const catena::Robot c = catena::load_robot(kDir / "cogiro.json");
  const catena::Robot k = catena::load_robot(kDir / "cogiro-calibrated.json");
  EXPECT_EQ(c.n(), 8);
  EXPECT_DOUBLE_EQ(c.b[3].x(), -0.50321);  // Table II as printed
  EXPECT_DOUBLE_EQ(k.b[3].x(), 0.4960);    // calibrated: cables 4 and 5 the other way round
  EXPECT_DOUBLE_EQ(k.b[4].x(), -0.5032);
  EXPECT_DOUBLE_EQ(c.tension_limit, 470.0);
  EXPECT_NE(c.sources.at("cable").find("assumed"), std::string::npos);
}

// The message of loading a tampered copy of the MARIONET-CRANE file.
std::string rejection(const std::function<void(json&)>& tamper, const std::string& text = "") {
  const fs::path p = fs::temp_directory_path() / ("catena-test-robot-" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(p);
    if (text.empty()) {
      json d = marionet();
      tamper(d);
      out << d.dump(1);
    } else {
      out << text;
    }
  }
  std::string what;
  try {
    catena::load_robot(p);
  } catch (const catena::RobotFileError& e) {
    what = e.what();
  }
  fs::remove(p);
  EXPECT_FALSE(what.empty()) << "the file was accepted";
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;  // names the file first
  return what;
}

void expect_rejects(const std::function<void(json&)>& tamper, std::initializer_list<const char*> parts) {
  const std::string msg = rejection(tamper);
  for (const char* part : parts)
    EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
}

TEST(RobotFile, RejectsMissingFields) {
  for (const char* f : {"name", "units", "A", "b", "cable", "platform", "tension_limit", "slice", "sources"})
    expect_rejects([f](json& d) { d.erase(f); }, {f, "missing"});
  expect_rejects([](json& d) { d["platform"].erase("mass"); }, {"platform.mass", "missing"});
  expect_rejects([](json& d) { d["slice"].erase("z"); }, {"slice.z", "missing"});
  expect_rejects([](json& d) { d["cable"].erase("mu"); }, {"cable.mu", "missing"});
}

TEST(RobotFile, RejectsUnknownFields) {
  expect_rejects([](json& d) { d["colour"] = "red"; }, {"'colour'", "unknown field"});
  expect_rejects([](json& d) { d["slice"]["zz"] = 1; }, {"'slice.zz'", "unknown field"});
  expect_rejects([](json& d) { d["cable"]["Young"] = 1; }, {"'cable.Young'", "unknown field"});
  expect_rejects([](json& d) { d["sources"]["A"] = {{"page", 3}}; }, {"sources.A", "must be a string"});
}

TEST(RobotFile, RejectsNonFiniteAndNonNumbers) {
  const std::string text = [] {
    std::string s = marionet().dump(1);
    const std::string from = "\"tension_limit\": 505";
    s.replace(s.find(from), from.size(), "\"tension_limit\": 1e999");
    return s;
  }();
  // JSON has no infinities: an overflowing literal fails at parse time, naming the number.
  const std::string msg = rejection({}, text);
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1e999"), std::string::npos) << msg;
  // A non-finite value in a parsed document (as a program may build one).
  for (const char* field : {"mass", "A"}) {
    json d = marionet();
    if (std::string(field) == "mass") d["platform"]["mass"] = std::nan("");
    else d["A"][0][0] = INFINITY;
    try {
      catena::robot_from_json(d, "inline.json");
      ADD_FAILURE() << "accepted a non-finite " << field;
    } catch (const catena::RobotFileError& e) {
      const std::string want = std::string("inline.json: field '") +
                               (std::string(field) == "mass" ? "platform.mass" : "A[0][0]") +
                               "': must be a finite number";
      EXPECT_EQ(e.what(), want);
    }
  }
  expect_rejects([](json& d) { d["A"][2][1] = "x"; }, {"A[2][1]", "must be a number"});
  expect_rejects([](json& d) { d["b"][0] = {1, 2}; }, {"b[0]", "3 numbers"});
}

TEST(RobotFile, RejectsFewerThanSixCables) {
  expect_rejects([](json& d) {
    d["A"].erase(5);
    d["b"].erase(5);
  }, {"'A'", "at least 6 cables"});
  expect_rejects([](json& d) { d["b"].erase(5); }, {"'b'", "has 5 points"});
}

TEST(RobotFile, RejectsNonPositiveCableDataAndMass) {
  expect_rejects([](json& d) { d["cable"]["E"] = 0; }, {"cable.E", "> 0"});
  expect_rejects([](json& d) { d["cable"]["mu"] = -0.1; }, {"cable.mu", "> 0"});
  expect_rejects([](json& d) { d["cable"]["diameter"] = 0; }, {"cable.diameter", "> 0"});
  expect_rejects([](json& d) {
    d["cable"].erase("diameter");
    d["cable"]["A0"] = -1e-6;
  }, {"cable.A0", "> 0"});
  expect_rejects([](json& d) { d["cable"]["A0"] = 1e-6; }, {"'cable'", "exactly one of"});
  expect_rejects([](json& d) { d["platform"]["mass"] = 0; }, {"platform.mass", "> 0"});
  expect_rejects([](json& d) {
    json c = d["cable"];
    d["cable"] = json::array({c, c, c, c, c, "ideal"});
    d["cable"][2]["E"] = -5;
  }, {"cable[2].E", "> 0"});
  expect_rejects([](json& d) { d["cable"] = "sagging"; }, {"'cable'", "\"ideal\""});
}

TEST(RobotFile, RejectsUnknownUnits) {
  expect_rejects([](json& d) { d["units"] = "inch"; }, {"'units'", "unknown units 'inch'"});
}

TEST(RobotFile, RejectsAWinchBelowItsAttachmentPoint) {
  expect_rejects([](json& d) { d["A"][3][2] = 150.0; }, {"'A[3]'", "cable 4", "not above"});
  expect_rejects([](json& d) { d["slice"]["z"] = 2000; }, {"A is not above B"});
}

TEST(RobotFile, RejectsUnreadableAndMalformedFiles) {
  const std::string msg = rejection({}, "{\"name\": ");
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  try {
    catena::load_robot("/nonexistent/robot.json");
    FAIL();
  } catch (const catena::RobotFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.json: cannot open: No such file or directory");
  }
}

TEST(RobotFile, AcceptsIdealCablesAndOptionalFields) {
  json d = marionet();
  d["cable"] = "ideal";
  d.erase("gravity");
  d["slice"].erase("L_max");
  const catena::Robot r = catena::robot_from_json(d, "inline");
  EXPECT_TRUE(r.cables[0].ideal);
  EXPECT_DOUBLE_EQ(r.g, 9.81);
  EXPECT_TRUE(std::isinf(r.slice.L_max));
}

}  // namespace
