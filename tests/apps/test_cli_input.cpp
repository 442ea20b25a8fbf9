// Bad input to the catena command, as a hostile user gives it: every case ends in bounded time
// (each run under `timeout`) with exit code 2 and one line naming the problem, and leaves no file
// behind; only regular files are ever written, and a run that is killed leaves no temporary.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;
using catena::test::catena;
using catena::test::Scratch;
using catena::test::CliRun;
using catena::test::expect_input_error;
using nlohmann::json;

const std::string kMarionet = CATENA_SOURCE_DIR "/robots/marionet-crane.json";
const std::string kFixture = CATENA_SOURCE_DIR "/tests/verify/data/mc_z2_subset.json";

json marionet() {
  std::ifstream in(kMarionet);
  return json::parse(in);
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

std::string robot_file(const Scratch& s, const std::function<void(json&)>& tamper, const std::string& name = "robot.json") {
  json d = marionet();
  tamper(d);
  return write(s / name, d.dump());
}

TEST(CliInput, DeeplyNestedRobotFileIsRefused) {
  const Scratch s;
  std::string deep;
  for (int k = 0; k < 70000; ++k) deep += "{\"a\":";
  deep += "1";
  for (int k = 0; k < 70000; ++k) deep += "}";
  json d = marionet();
  d["sources"] = "@@";
  std::string text = d.dump();
  text.replace(text.find("\"@@\""), 4, deep);
  const std::string p = write(s / "deep.json", text);
  expect_input_error(catena("ik " + p + " --pose 2,8,2"), "nested deeper than 64 levels");
  expect_input_error(catena("trace " + p + " -o " + (s / "r.json").string()), "nested deeper than 64 levels");
  EXPECT_EQ(s.files(), std::vector<std::string>{"deep.json"});
}

TEST(CliInput, RepeatedKeysAreRefused) {
  const Scratch s;
  std::string text = catena::test::slurp(kMarionet);
  text.insert(text.find('{') + 1, "\"tension_limit\": 700, ");
  const std::string p = write(s / "twice.json", text);
  expect_input_error(catena("ik " + p + " --pose 2,8,2"), "JSON key 'tension_limit' given twice");
  // In a nested object of a report, named by its path.
  std::string rep = catena::test::slurp(kFixture);
  rep.insert(rep.find("\"T\""), "\"T\": 400, ");
  expect_input_error(catena("verify " + write(s / "r.json", rep)), "JSON key 'T' given twice in the object at 'slice'");
}

TEST(CliInput, DeeplyNestedReportIsRefused) {
  const Scratch s;
  std::string rep = catena::test::slurp(kFixture);
  std::string deep;
  for (int k = 0; k < 70000; ++k) deep += "[";
  for (int k = 0; k < 70000; ++k) deep += "]";
  rep.insert(rep.find("\"notes\""), "\"deep\": " + deep + ", ");
  expect_input_error(catena("verify " + write(s / "r.json", rep) + " -o " + (s / "v.json").string()), "nested deeper");
  EXPECT_FALSE(fs::exists(s / "v.json"));
}

// Physical values far outside the model's range: refused by the reader, naming the field, instead
// of an internal error after minutes.
TEST(CliInput, AbsurdRobotValuesAreRefused) {
  const Scratch s;
  struct Case {
    const char* field;
    std::function<void(json&, double)> set;
  };
  const std::vector<Case> cases = {
      {"cable.E", [](json& d, double v) { d["cable"]["E"] = v; }},
      {"cable.diameter", [](json& d, double v) { d["cable"]["diameter"] = v; }},
      {"cable.mu", [](json& d, double v) { d["cable"]["mu"] = v; }},
      {"platform.mass", [](json& d, double v) { d["platform"]["mass"] = v; }},
      {"gravity", [](json& d, double v) { d["gravity"] = v; }},
      {"tension_limit", [](json& d, double v) { d["tension_limit"] = v; }},
  };
  for (const Case& c : cases)
    for (double v : {1e308, 1e-300}) {
      SCOPED_TRACE(std::string(c.field) + " = " + std::to_string(v));
      const std::string p = robot_file(s, [&](json& d) { c.set(d, v); });
      expect_input_error(catena("ik " + p + " --pose 2,8,2"), std::string("field '") + c.field + "': must lie in");
      expect_input_error(catena("trace " + p + " -o " + (s / "r.json").string()), c.field);
    }
  EXPECT_EQ(s.files(), std::vector<std::string>{"robot.json"});
}

TEST(CliInput, DegenerateGeometryIsRefused) {
  const Scratch s;
  const std::string same = robot_file(s, [](json& d) {
    for (auto& a : d["A"]) a = d["A"][0];
  });
  expect_input_error(catena("ik " + same + " --pose 2,8,2"), "no equilibrium");
  expect_input_error(catena("trace " + same + " -o " + (s / "r.json").string()), "no equilibrium");
  // Every cable attached at one point: their lines meet there, nothing holds the orientation.
  const std::string one_point = robot_file(s, [](json& d) {
    for (auto& b : d["b"]) b = {0, 0, 0};
  }, "point.json");
  expect_input_error(catena("ik " + one_point + " --pose 2,8,2"), "wrench matrix is singular");
  expect_input_error(catena("trace " + one_point + " -o " + (s / "r.json").string()), "wrench matrix is singular");
  EXPECT_FALSE(fs::exists(s / "r.json"));
}

// Robots the commands do not handle: 7 cables (trace, ik), 12 and a million (ik).
TEST(CliInput, UnsupportedCableCountsAreRefused) {
  const Scratch s;
  const auto with_cables = [&](int n, const std::string& name) {
    return robot_file(
        s,
        [n](json& d) {
          const json A = d["A"], b = d["b"];
          d["A"] = json::array();
          d["b"] = json::array();
          for (int i = 0; i < n; ++i) {
            json a = A[i % 6];
            a[2] = a[2].get<double>() - 50.0 * (i / 6);  // another winch half a metre lower (cm)
            d["A"].push_back(a);
            d["b"].push_back(b[i % 6]);
          }
        },
        name);
  };
  expect_input_error(catena("trace " + with_cables(7, "r7.json") + " -o " + (s / "r.json").string()),
                     "the tracer handles robots of 6 or 8 cables");
  expect_input_error(catena("ik " + with_cables(7, "r7.json") + " --pose 2,8,2"), "ik handles robots of 6 or 8 cables");
  expect_input_error(catena("ik " + with_cables(12, "r12.json") + " --pose 2,8,2"), "ik handles robots of 6 or 8 cables");
  {
    std::string A, b;
    for (int i = 0; i < 1000000; ++i) {
      A += i ? ",[0,0,9]" : "[0,0,9]";
      b += i ? ",[0,0,0]" : "[0,0,0]";
    }
    json d = marionet();
    d["A"] = "@A";
    d["b"] = "@b";
    std::string text = d.dump();
    text.replace(text.find("\"@A\""), 4, "[" + A + "]");
    text.replace(text.find("\"@b\""), 4, "[" + b + "]");
    expect_input_error(catena("ik " + write(s / "r1e6.json", text) + " --pose 2,8,2"), "at most 64 cables");
  }
  EXPECT_FALSE(fs::exists(s / "r.json"));
}

TEST(CliInput, RobotPathThatIsADirectoryIsRefused) {
  const Scratch s;
  fs::create_directories(s / "robot.json");
  expect_input_error(catena("ik " + (s / "robot.json").string() + " --pose 2,8,2"), "is a directory");
  expect_input_error(catena("trace " + (s / "robot.json").string() + " -o " + (s / "r.json").string()), "is a directory");
  expect_input_error(catena("verify " + (s / "robot.json").string()), "is a directory");
}

// NaN is not "not given": the robot file's value is not used in its place.
TEST(CliInput, NonFiniteOptionsAreRefused) {
  const Scratch s;
  const std::string out = " -o " + (s / "r.json").string();
  for (const char* opt : {"--T nan", "--z nan", "--T inf", "--lmax nan", "--hmin nan", "--step nan"})
    expect_input_error(catena(std::string("trace marionet-crane ") + opt + out), std::string(opt).substr(0, 4));
  expect_input_error(catena("ik marionet-crane --pose 2,8,2 --all --T nan"), "--T");
  expect_input_error(catena("ik marionet-crane --pose 2,8,2 --all --lmax nan"), "--lmax");
  EXPECT_TRUE(s.files().empty());
}

// Options that would run without end or return nothing: refused before the work.
TEST(CliInput, DegenerateOptionsAreRefused) {
  const Scratch s;
  const std::string out = " -o " + (s / "r.json").string();
  expect_input_error(catena("trace marionet-crane --T 1e12" + out), "--T: a tension limit must lie in");
  expect_input_error(catena("trace marionet-crane --T 100" + out), "cannot carry the platform's weight");
  expect_input_error(catena("trace marionet-crane --step 1e-12" + out), "--step must lie in [0.01, 10] m");
  expect_input_error(catena("trace marionet-crane --step 100" + out), "--step must lie in");
  expect_input_error(catena("trace marionet-crane --start 1e300,8" + out), "more than 10000 m from the origin");
  expect_input_error(catena("trace marionet-crane --start 40,8" + out), "outside the anchors' extent in x");
  expect_input_error(catena("trace marionet-crane --z 50" + out), "A is not above B");
  expect_input_error(catena("trace marionet-crane --threads 100000" + out), "--threads");
  expect_input_error(catena("trace marionet-crane --lmax -5" + out), "--lmax");
  expect_input_error(catena("trace marionet-crane --lmax 25 --no-lmax" + out), "exclude each other");
  expect_input_error(catena("trace marionet-crane --rpy 0,5" + out), "--rpy must be roll,pitch,yaw");
  expect_input_error(catena("trace marionet-crane --rpy 0,0,400" + out), "--rpy: angles must lie in [-360, 360]");
  expect_input_error(catena("trace marionet-crane --rpy 0,nan,0" + out), "--rpy");
  expect_input_error(catena("ik marionet-crane --pose 2,8,2 --all --threads 0"), "--threads");
  EXPECT_TRUE(s.files().empty());
}

// The robot file's slice.L_max and slice.h_min are the trace's defaults, not parsed and dropped:
// cables of at most 3 m, or no cable point below 3 m, exclude the start pose (2, 8, 2), whose
// cables are 7 to 10 m long and attached at 1.93 m; --no-lmax / --no-hmin lift them.
TEST(CliInput, TheRobotFilesLengthAndAltitudeLimitsAreUsed) {
  const Scratch s;
  const std::string out = " -o " + (s / "r.json").string();
  const std::string short_cables = robot_file(s, [](json& d) { d["slice"]["L_max"] = 300; }, "lmax.json");
  expect_input_error(catena("-q trace " + short_cables + out), "start pose (2, 8) is outside the workspace");
  const std::string high_floor = robot_file(s, [](json& d) { d["slice"]["h_min"] = 300; }, "hmin.json");
  expect_input_error(catena("-q trace " + high_floor + out), "start pose (2, 8) is outside the workspace");
  expect_input_error(catena("trace " + short_cables + " --lmax 2.5 --no-lmax" + out), "exclude each other");
  expect_input_error(catena("trace " + robot_file(s, [](json& d) { d["slice"]["L_max"] = -5; }, "neg.json") + out),
                     "field 'slice.L_max': must be > 0");
  EXPECT_EQ(s.files(), (std::vector<std::string>{"hmin.json", "lmax.json", "neg.json"}));
}

// Devices and folders are never replaced by a regular file; the check comes before the work.
TEST(CliInput, OutputsThatAreNotRegularFilesAreRefused) {
  const Scratch s;
  const bool full_csv_before = fs::exists("/dev/full.csv");
  for (const char* dev : {"/dev/null", "/dev/full"}) {
    expect_input_error(catena(std::string("trace marionet-crane -o ") + dev), "not a regular file");
    struct stat st {};
    ASSERT_EQ(::stat(dev, &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << dev << " was replaced";
  }
  EXPECT_EQ(fs::exists("/dev/full.csv"), full_csv_before);
  // /dev/stdout a pipe: refused (there is no regular file to write).
  const std::string err = (s / "err").string();
  const int status = std::system(("bash -c 'set -o pipefail; timeout -s KILL 60 " CATENA_BINARY_DIR
                                  "/apps/catena trace marionet-crane -o /dev/stdout 2>" + err + " | cat >/dev/null'").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
  EXPECT_EQ(catena::test::slurp(err).rfind("catena: error: cannot write /dev/stdout", 0), 0u) << catena::test::slurp(err);
  fs::remove(err);
  expect_input_error(catena("verify " + kFixture + " -o /dev/full"), "not a regular file");
  fs::create_directories(s / "out");
  expect_input_error(catena("trace marionet-crane -o " + (s / "out").string()), "is a directory");
  expect_input_error(catena("verify " + kFixture + " -o " + (s / "out").string()), "is a directory");
  EXPECT_EQ(s.files(), std::vector<std::string>{"out"});
  EXPECT_TRUE(fs::is_empty(s / "out"));
}

TEST(CliInput, TraceKeepsTheReportAndItsPolylinesApart) {
  const Scratch s;
  expect_input_error(catena("trace marionet-crane -o " + (s / "r.csv").string()), "name it .json");
  // The CSV cannot be written: refused before the trace, and no JSON is left either.
  fs::create_directories(s / "r.csv");
  expect_input_error(catena("trace marionet-crane -o " + (s / "r.json").string()), "r.csv: is a directory");
  EXPECT_EQ(s.files(), std::vector<std::string>{"r.csv"});
}

// Through a symbolic link the file it names is written; the link stays a link.
TEST(CliInput, OutputThroughASymbolicLinkKeepsTheLink) {
  const Scratch s;
  fs::create_directories(s / "data");
  write(s / "data" / "v.json", "old");
  fs::create_symlink(s / "data" / "v.json", s / "link.json");
  const CliRun r = catena("-q verify " + kFixture + " --allow-uncertain --threads 2 -o " + (s / "link.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(s / "link.json"));
  EXPECT_TRUE(json::parse(catena::test::slurp(s / "data" / "v.json")).contains("summary"));
  EXPECT_EQ(s.files(), (std::vector<std::string>{"data", "link.json"}));
  std::vector<std::string> data;
  for (const auto& e : fs::directory_iterator(s / "data")) data.push_back(e.path().filename().string());
  EXPECT_EQ(data, std::vector<std::string>{"v.json"});
}

// catena verify proves the report as a whole: the default MARIONET-CRANE report with its region's
// polygon scaled 3 times (its area with it) exits 1 naming the region (it exited 0, "all
// certified"); emptied of its arcs and end-points, the schema refuses it (exit 2).
TEST(CliInput, VerifyRefusesATamperedWholeReport) {
  const Scratch s;
  const std::string whole = CATENA_SOURCE_DIR "/tests/verify/data/mc505.json";
  json r = json::parse(catena::test::slurp(whole));
  json& poly = r["regions"][0]["polygon"];
  const double ox = poly[0][0], oy = poly[0][1];
  for (auto& p : poly) p = {ox + 3.0 * (p[0].get<double>() - ox), oy + 3.0 * (p[1].get<double>() - oy)};
  r["regions"][0]["area"] = 9.0 * r["regions"][0]["area"].get<double>();
  r["union_area"] = r["regions"][0]["area"];
  const CliRun v = catena("-q verify " + write(s / "scaled.json", r.dump()) + " --threads 2");
  EXPECT_EQ(v.code, 1) << v.err;
  EXPECT_NE(v.out.find("not certified: region arc -1 index 0: region: region 0: edge 0"), std::string::npos) << v.out;
  json e = json::parse(catena::test::slurp(whole));
  e["arcs"] = json::array();
  e["end_points"] = json::array();
  expect_input_error(catena("-q verify " + write(s / "empty.json", e.dump())), "field 'regions[0].arcs': 4 ids, at most 0");
  const CliRun ok = catena("-q verify " + whole + " --threads 2");
  EXPECT_EQ(ok.code, 0) << ok.err;
}

// A run interrupted by a signal removes its temporaries; one killed outright leaves its temporary,
// and the next run writing that file removes it.
TEST(CliInput, AKilledRunLeavesNoTemporaryBehind) {
  const Scratch s;
  const fs::path out = s / "r.json";
  const auto start = [&] {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(CATENA_BINARY_DIR "/apps/catena", "catena", "trace", "marionet-crane", "-o", out.c_str(), nullptr);
      ::_exit(127);
    }
    // The temporaries exist from the start of the run: wait until they are there.
    for (int k = 0; k < 600000 && s.files().size() < 2; ++k) ::usleep(100);
    return pid;
  };
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const pid_t pid = start();
    ASSERT_EQ(s.files().size(), 2u) << "no temporaries seen";
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    EXPECT_TRUE(s.files().empty()) << "signal " << sig << " left " << s.files().front();
  }
  const pid_t pid = start();
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const auto left = s.files();
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].rfind(".r.tmp" + std::to_string(pid), 0), 0u) << left[0];
  // A later run writing r.json removes the dead run's temporaries of r.json and r.csv.
  expect_input_error(catena("trace marionet-crane --step 1e-12 -o " + out.string()), "--step");
  EXPECT_EQ(s.files().size(), 2u) << "refused before the outputs are opened";
  const CliRun v = catena("-q verify " + kFixture + " --allow-uncertain --threads 2 -o " + out.string());
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(s.files(), std::vector<std::string>{"r.json"});
}

}  // namespace

namespace {

TEST(CliInput, PaveRefusesBadOptions) {
  const Scratch s;
  const std::string out = " -o " + (s / "p.json").string();
  expect_input_error(catena("pave marionet-crane --window 1,0,0,1" + out), "--window must be x0,x1,y0,y1 with x0 < x1");
  expect_input_error(catena("pave marionet-crane --window 1,2,3" + out), "--window must be x0,x1,y0,y1 in metres");
  expect_input_error(catena("pave marionet-crane --window 0,1,0,nan" + out), "--window");
  expect_input_error(catena("pave marionet-crane --min-cell 0" + out), "--min-cell must lie in (0, 10] m");
  expect_input_error(catena("pave marionet-crane --min-cell nan" + out), "--min-cell");
  expect_input_error(catena("pave marionet-crane --threads 0" + out), "--threads");
  expect_input_error(catena("pave marionet-crane --T nan" + out), "--T");
  expect_input_error(catena("pave cogiro-calibrated" + out), "catena pave handles robots of 6 cables");
  expect_input_error(catena("pave marionet-crane -o /dev/null"), "not a regular file");
  fs::create_directories(s / "out");
  expect_input_error(catena("pave marionet-crane -o " + (s / "out").string()), "is a directory");
  EXPECT_EQ(s.files(), std::vector<std::string>{"out"});
}

// A small paving around the start pose: verify proves it (exit 0), and refuses it (exit 1) when one
// outside cell's direction is reversed; a paving whose cells no longer tile the window is bad input.
TEST(CliInput, VerifyProvesAPavingAndRefusesATamperedOne) {
  const Scratch s;
  const std::string p = (s / "p.json").string();
  const CliRun run = catena("-q pave marionet-crane --window 1.5,6.5,6,10 --min-cell 0.05 -o " + p);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(catena("-q verify " + p).code, 0);
  json d;
  {
    std::ifstream in(p);
    d = json::parse(in);
  }
  bool flipped = false;
  for (auto& c : d["cells"])
    if (c["kind"] == "outside" && c["outside"]["reason"] == "equilibrium") {
      for (auto& y : c["outside"]["y"]) y = -y.get<double>();
      flipped = true;
      break;
    }
  ASSERT_TRUE(flipped) << "no outside cell in the window";
  write(s / "flipped.json", d.dump());
  EXPECT_EQ(catena("-q verify " + (s / "flipped.json").string()).code, 1);
  d["cells"].erase(d["cells"].begin());
  write(s / "gap.json", d.dump());
  expect_input_error(catena("verify " + (s / "gap.json").string()), "tile");
  // Drawn under the arcs of its slice's trace; a trace of another slice is refused.
  const std::string t = (s / "t.json").string();
  ASSERT_EQ(catena("-q trace marionet-crane --no-regions -o " + t).code, 0);
  const CliRun plot = catena("-q plot " + t + " --paving " + p + " -o " + (s / "t.png").string());
  EXPECT_EQ(plot.code, 0) << plot.err;
  EXPECT_TRUE(fs::exists(s / "t.png"));
  const std::string t520 = (s / "t520.json").string();
  ASSERT_EQ(catena("-q trace marionet-crane --T 520 --no-regions --no-singular -o " + t520).code, 0);
  expect_input_error(catena("plot " + t520 + " --paving " + p + " -o " + (s / "u.png").string()),
                     "a paving of another slice");
}

}  // namespace
