// catena ik, run as a user runs it: the model.md values, the JSON shape, and every bad input
// giving one line on stderr and exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;
using catena::test::catena;
using catena::test::CliRun;
using catena::test::expect_input_error;
using catena::test::slurp;

const std::string kMarionet = CATENA_SOURCE_DIR "/robots/marionet-crane.json";

TEST(CliIk, TableShowsTheModelMdValues) {
  const CliRun r = catena("ik " + kMarionet + " --pose 2,8,2");
  ASSERT_EQ(r.code, 0) << r.err;
  // The rows "i Fx Fz L0 T_B T_A lowest": model.md's values to 4 significant digits.
  const double want[6][4] = {{298.46, -185.01, 10.2225, 351.15}, {302.73, -171.84, 14.3313, 348.10},
                             {191.77, -168.42, 11.8654, 255.23}, {354.15, -146.40, 12.5102, 383.21},
                             {260.77, -148.29, 10.4431, 299.99}, {143.55, -161.04, 7.9787, 215.73}};
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    std::istringstream ls(line);
    int i = 0;
    double v[6];
    if (!(ls >> i >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]) || i < 1 || i > 6) continue;
    for (int k = 0; k < 4; ++k) {
      const double w = want[i - 1][k];
      EXPECT_NEAR(v[k], w, 0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(w))) - 3)) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 6) << r.out;
  EXPECT_NE(r.out.find("residual"), std::string::npos);
}

TEST(CliIk, JsonHasTheDocumentedFields) {
  const CliRun r = catena("ik marionet-crane --pose 2,8,2 --json");  // a shipped robot by name
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "MARIONET-CRANE");
  EXPECT_EQ(j["pose"].size(), 6u);
  ASSERT_EQ(j["solutions"].size(), 1u);
  const auto& s = j["solutions"][0];
  ASSERT_EQ(s["cables"].size(), 6u);
  const double TB[] = {351.15, 348.10, 255.23, 383.21, 299.99, 215.73};
  for (int i = 0; i < 6; ++i) {
    const auto& c = s["cables"][i];
    for (const char* f : {"Fx", "Fz", "L0", "tension_B", "tension_A", "lowest_z"})
      EXPECT_TRUE(c.contains(f) && c[f].is_number()) << f;
    EXPECT_NEAR(c["tension_B"].get<double>(), TB[i], 0.006);
  }
  EXPECT_LE(s["residual"].get<double>(), 1e-9);
}

TEST(CliIk, EightCablesAndOrientation) {
  const CliRun r = catena("ik cogiro-calibrated --pose 0,0,2,0,0,0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["solutions"][0]["cables"].size(), 8u);
}

// More than 6 cables: the tension margin in the table and in the JSON (the values measured in
// tests/robots_redundant), the exact option, and a bad --tension.
TEST(CliIk, EightCablesPrintTheTensionMargin) {
  const CliRun r = catena("ik cogiro-calibrated --pose 0,0,2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& m = j["margin"];
  EXPECT_NEAR(m["value"].get<double>(), 400.02, 0.01);
  EXPECT_EQ(m["active"], nlohmann::json::parse("[2, 7, 8]"));
  EXPECT_EQ(m["tension"], "B");
  EXPECT_NEAR(m["distance_to_T"].get<double>(), 470.0 - m["value"].get<double>(), 1e-9);
  EXPECT_TRUE(m["inside"].get<bool>());
  EXPECT_EQ(m["multipliers"].size(), 8u);
  EXPECT_NEAR(m["ideal"]["value"].get<double>(), 391.38, 0.01);
  // The solution shown is the argmin: its largest tension at B is the margin.
  double tmax = 0.0;
  for (const auto& c : j["solutions"][0]["cables"]) tmax = std::max(tmax, c["tension_B"].get<double>());
  EXPECT_NEAR(tmax, m["value"].get<double>(), 1e-6);

  const CliRun t = catena("ik cogiro --pose 0,0,2");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("tension margin"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("778.2"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("outside"), std::string::npos) << t.out;

  const CliRun a = catena("ik cogiro-calibrated --pose 0,0,2 --tension A --json");
  ASSERT_EQ(a.code, 0) << a.err;
  const double va = nlohmann::json::parse(a.out)["margin"]["value"].get<double>();
  EXPECT_GT(va, m["value"].get<double>());
  EXPECT_NEAR(va, 401.63, 0.01);
  expect_input_error(catena("ik cogiro-calibrated --pose 0,0,2 --tension C"), "--tension");
}

TEST(CliIk, BadPoseSyntax) {
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8"), "expected 3 or 6 numbers");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,abc,2"), "'abc' is not a number");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,2,"), "trailing comma");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,2x"), "'2x' is not a number");
}

TEST(CliIk, NonFiniteNumbers) {
  expect_input_error(catena("ik " + kMarionet + " --pose 2,nan,2"), "not a finite number");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,inf"), "not a finite number");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,1e999"), "not a finite number");
}

TEST(CliIk, UnknownOrBadRobotFile) {
  expect_input_error(catena("ik /nonexistent/robot.json --pose 2,8,2"), "/nonexistent/robot.json: cannot open");
  const fs::path bad = fs::temp_directory_path() / ("catena-bad-" + std::to_string(::getpid()) + ".json");
  {
    std::string text = slurp(kMarionet);
    const std::string from = "\"E\": 1e9";
    text.replace(text.find(from), from.size(), "\"E\": -1e9");
    std::ofstream(bad) << text;
  }
  expect_input_error(catena("ik " + bad.string() + " --pose 2,8,2"), "field 'cable.E': must be > 0");
  fs::remove(bad);
}

TEST(CliIk, PoseOutsideTheWorkspace) {
  expect_input_error(catena("ik " + kMarionet + " --pose 40,8,2"), "outside the anchors' extent in x");
}

// --all at a pose with a second kineto-static branch (T = 700 N): both certified solutions, one
// with cable 6 paid out to tens of metres, the JSON fields of the issue, and the limits echoed.
TEST(CliIk, AllSolutionsAtASecondBranchPose) {
  const CliRun r = catena("ik " + kMarionet + " --pose 2,10,2 --all --T 700 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("T").get<double>(), 700.0);
  EXPECT_EQ(j.at("L_max").get<double>(), 100.0);
  ASSERT_EQ(j.at("solutions").size(), 2u);
  EXPECT_TRUE(j.at("undecided").empty());
  double longest = 0.0;
  for (const auto& s : j.at("solutions")) {
    EXPECT_TRUE(s.at("certified").get<bool>());
    ASSERT_EQ(s.at("cables").size(), 6u);
    for (const auto& c : s.at("cables")) {
      const auto box = c.at("L0_box");
      EXPECT_LE(box[0].get<double>(), c.at("L0").get<double>());
      EXPECT_LE(c.at("L0").get<double>(), box[1].get<double>());
      EXPECT_GT(c.at("Fx").get<double>(), 0.0);
      EXPECT_LE(std::hypot(c.at("Fx").get<double>(), c.at("Fz").get<double>()), 700.0);
    }
    longest = std::max(longest, s.at("cables")[5].at("L0").get<double>());
  }
  EXPECT_GT(longest, 20.0);  // cable 6 of the second branch
  EXPECT_GT(j.at("stats").at("charts").get<int>(), 0);
  EXPECT_GT(j.at("stats").at("boxes").get<long>(), 0);
  // At the robot file's 505 N the same pose has one solution.
  const CliRun r505 = catena("ik " + kMarionet + " --pose 2,10,2 --all --json");
  ASSERT_EQ(r505.code, 0) << r505.err;
  EXPECT_EQ(nlohmann::json::parse(r505.out).at("solutions").size(), 1u);
}

TEST(CliIk, BadTensionLimit) {
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,2 --all --T -5"), "--T");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,2 --all --T 0"), "--T");
  expect_input_error(catena("ik " + kMarionet + " --pose 2,8,2 --all --T inf"), "--T");
}

}  // namespace
