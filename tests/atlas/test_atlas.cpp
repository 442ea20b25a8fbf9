// catena atlas as a user runs it: the same atlas alone and under mpirun -n 2 gives the same files
// (but for the times), a second run does nothing, a run killed midway and started again ends with
// the same index, a corrupt file is redone, a slice that outruns its timeout is recorded so, and
// bad SPECs are refused.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using catena::test::catena;
using catena::test::Scratch;
using catena::test::expect_input_error;
using catena::test::slurp;
using nlohmann::json;

// 12 MARIONET-CRANE slices: z = 1.5 to 3 m by 0.3, T = 505 and 520 N, certified and verified.
const char* kSpec = R"({"robots": "marionet-crane", "z": {"from": 1.5, "to": 3, "step": 0.3}, "T": [505, 520]})";

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

json read_json(const fs::path& p) { return json::parse(slurp(p)); }

// Every file of an atlas, by path within it, with what may differ between two runs taken out: the
// times of the reports, the outcomes and the index.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string(), name = e.path().filename().string();
    std::string text = slurp(e.path());
    if (name.ends_with(".report.json")) {
      json j = json::parse(text);
      j.erase("timings");
      text = j.dump();
    } else if (name.ends_with(".slice.json")) {
      json j = json::parse(text);
      j.erase("seconds");
      text = j.dump();
    } else if (name == "index.json") {
      json j = json::parse(text);
      for (json& r : j["slices"]) r.erase("seconds");
      text = j.dump();
    } else if (name == "index.csv") {
      std::string kept, line;
      std::istringstream in(text);
      while (std::getline(in, line)) kept += line.substr(0, line.rfind(',')) + "\n";
      text = kept;
    }
    out[rel] = text;
  }
  return out;
}

// The files that differ between two atlases, or are in one only (names only: the contents are
// megabytes).
std::vector<std::string> differences(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> out;
  for (const auto& [name, text] : a)
    if (!b.count(name) || b.at(name) != text) out.push_back(name);
  for (const auto& [name, text] : b)
    if (!a.count(name)) out.push_back(name + " (only in the second)");
  return out;
}

// An ASCII PLY whose header counts its vertices and edges, every vertex at one of the stack's z,
// every edge between two of them.
void expect_ply(const fs::path& p, const json& zs) {
  std::istringstream in(slurp(p));
  std::string line;
  long nv = -1, ne = -1;
  std::getline(in, line);
  ASSERT_EQ(line, "ply");
  std::getline(in, line);
  ASSERT_EQ(line, "format ascii 1.0");
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) nv = std::stol(line.substr(15));
    if (line.rfind("element edge ", 0) == 0) ne = std::stol(line.substr(13));
  }
  ASSERT_GT(nv, 0);
  ASSERT_GT(ne, 0);
  for (long k = 0; k < nv; ++k) {
    double x, y, z;
    ASSERT_TRUE(bool(in >> x >> y >> z)) << p;
    EXPECT_TRUE(std::any_of(zs.begin(), zs.end(), [&](const json& v) { return std::fabs(v.get<double>() - z) < 1e-6; }));
  }
  for (long k = 0; k < ne; ++k) {
    long a, b;
    ASSERT_TRUE(bool(in >> a >> b)) << p;
    EXPECT_TRUE(a >= 0 && a < nv && b >= 0 && b < nv);
  }
  EXPECT_FALSE(bool(in >> line));  // nothing more
}

// `mpirun -n 2 catena ...` (as root too, on fewer cores than ranks).
catena::test::CliRun mpirun(const std::string& args) {
  return catena(args, 900, CATENA_MPIEXEC " --allow-run-as-root --oversubscribe -n 2");
}

int count_files(const fs::path& dir, const std::string& suffix) {
  int n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    n += it->path().filename().string().ends_with(suffix);
  return n;
}

TEST(Atlas, AloneUnderMpiRerunAndResumeGiveTheSameAtlas) {
  const Scratch s;
  const std::string spec = write(s / "spec.json", kSpec);
  const fs::path alone = s / "alone", mpi = s / "mpi", resumed = s / "resumed";

  const auto first = catena("atlas " + spec + " -o " + alone.string() + " --threads 2");
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  const json index = read_json(alone / "index.json");
  ASSERT_EQ(index["slices"].size(), 12u);
  int done = 0;
  for (const json& r : index["slices"]) {
    done += r["status"] == "done";
    if (r["status"] == "done") {
      EXPECT_TRUE(fs::exists(alone / r["files"]["report"].get<std::string>()));
      EXPECT_GT(r["union_area"].get<double>(), 0.0);
    } else {
      EXPECT_FALSE(r["reason"].get<std::string>().empty());  // a failure says why
    }
  }
  EXPECT_EQ(first.code, done == 12 ? 0 : 1);
  EXPECT_GE(done, 10);
  EXPECT_EQ(index["stacks"].size(), 2u);  // one per T
  for (const json& st : index["stacks"]) {
    double volume = 0.0;
    const auto& z = st["z"];
    const auto& a = st["union_area"];
    for (std::size_t i = 1; i < z.size(); ++i)
      if (!a[i].is_null() && !a[i - 1].is_null())
        volume += 0.5 * (a[i].get<double>() + a[i - 1].get<double>()) * (z[i].get<double>() - z[i - 1].get<double>());
    EXPECT_NEAR(st["volume"].get<double>(), volume, 1e-9 * volume);
    EXPECT_FALSE(st["volume_certified"].get<bool>());
    expect_ply(alone / st["ply"].get<std::string>(), z);
  }
  const auto reference = contents(alone);

  // A second run finds every slice done and changes nothing.
  const auto again = catena("atlas " + spec + " -o " + alone.string());
  EXPECT_EQ(again.code, first.code) << again.err;
  EXPECT_NE(again.err.find("0 done, 12 skipped"), std::string::npos) << again.err;
  EXPECT_EQ(differences(contents(alone), reference), std::vector<std::string>{});

  // A truncated report and a corrupt verify output are redone, the rest kept.
  const auto& rows = index["slices"];
  const fs::path report = alone / rows[2]["files"]["report"].get<std::string>();
  const fs::path verify = alone / rows[7]["files"]["verify"].get<std::string>();
  fs::resize_file(report, fs::file_size(report) / 2);
  write(verify, "{\"summary\": ");
  const auto repair = catena("atlas " + spec + " -o " + alone.string());
  EXPECT_EQ(repair.code, first.code) << repair.err;
  EXPECT_NE(repair.err.find("2 done, 10 skipped"), std::string::npos) << repair.err;
  EXPECT_EQ(differences(contents(alone), reference), std::vector<std::string>{});

  const auto ranks = mpirun("atlas " + spec + " -o " + mpi.string());
  EXPECT_EQ(ranks.code, first.code) << ranks.err;
  EXPECT_EQ(differences(contents(mpi), reference), std::vector<std::string>{});

  // Killed once three slices are recorded, then started again.
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const std::string exe = CATENA_BINARY_DIR "/apps/catena", out = resumed.string();
  std::vector<char*> argv{const_cast<char*>(exe.c_str()), const_cast<char*>("atlas"), const_cast<char*>(spec.c_str()),
                          const_cast<char*>("-o"), const_cast<char*>(out.c_str()), const_cast<char*>("--threads"),
                          const_cast<char*>("2"), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  for (int k = 0; k < 6000 && count_files(resumed, ".slice.json") < 3; ++k)
    ::usleep(100000);  // poll every 0.1 s for the slices recorded so far
  const int before = count_files(resumed, ".slice.json");
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_GE(before, 3);
  ASSERT_LT(before, 12) << "the run ended before it was killed";
  EXPECT_FALSE(fs::exists(resumed / "index.json"));
  const auto restart = catena("atlas " + spec + " -o " + out + " --threads 2");
  EXPECT_EQ(restart.code, first.code) << restart.err;
  const std::string skipped = restart.err.substr(restart.err.rfind("done, ") + 6);
  EXPECT_GE(std::atoi(skipped.c_str()), before) << restart.err;  // what was recorded is not redone
  EXPECT_EQ(differences(contents(resumed), reference), std::vector<std::string>{});  // no temporary left either

  // Its figures: area against z and the stacked borders in 3-D, both PNG.
  const std::string plot = "/usr/bin/python3 " CATENA_SOURCE_DIR "/scripts/plot_atlas.py " + alone.string();
  ASSERT_EQ(std::system(plot.c_str()), 0) << plot;
  for (const char* name : {"area.png", "stacks.png"}) {
    std::ifstream f(alone / name, std::ios::binary);
    std::string magic(8, '\0');
    f.read(magic.data(), 8);
    EXPECT_EQ(magic, std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  }
}

// COGIRO's z = 2 m slice takes about a minute to trace and verify on 2 cores (3 s and 50 s), a
// hundred times the 0.5 s allowed; the z = 200 m slice is refused by the tracer in milliseconds.
TEST(Atlas, SliceOverItsTimeoutIsRecordedAndRunAgain) {
  const Scratch s;
  const std::string spec =
      write(s / "spec.json", R"({"robots": "cogiro-calibrated", "z": [2, 200], "timeout": 0.5})");
  const auto r = catena("atlas " + spec + " -o " + (s / "a").string());
  EXPECT_EQ(r.code, 1) << r.err;
  const json index = read_json(s / "a" / "index.json");
  EXPECT_EQ(index["slices"][0]["status"], "timeout");
  EXPECT_EQ(index["slices"][1]["status"], "failed");  // z = 200 m: above the anchors
  EXPECT_NE(index["slices"][1]["reason"].get<std::string>().find("start pose"), std::string::npos) << index.dump();
  EXPECT_EQ(count_files(s / "a", ".report.json"), 0);
  const auto again = catena("atlas " + spec + " -o " + (s / "a").string());
  EXPECT_NE(again.err.find("1 skipped"), std::string::npos) << again.err;  // the failure is kept, the timeout redone
  EXPECT_NE(again.err.find("1 timed out"), std::string::npos) << again.err;
  const auto retry = catena("atlas " + spec + " -o " + (s / "a").string() + " --retry-failed");
  EXPECT_NE(retry.err.find("0 skipped"), std::string::npos) << retry.err;
  EXPECT_NE(retry.err.find("1 failed, 1 timed out"), std::string::npos) << retry.err;
}

// Orientations are a dimension of the grid: each its own stack, reaching the trace as --rpy; a zero
// orientation gives the report of the robot file's own (zero) orientation, bit for bit.
TEST(Atlas, OrientationsAreSlicesOfTheirOwn) {
  const Scratch s;
  const std::string spec = write(s / "spec.json", R"({"robots": "marionet-crane", "z": 2, "T": 505,
      "rpy_deg": [[0, 0, 0], [0, 0, 5]], "certified": false})");
  const auto run = catena("atlas " + spec + " -o " + (s / "a").string() + " --threads 2");
  ASSERT_EQ(run.code, 0) << run.err;
  const json index = read_json(s / "a" / "index.json");
  ASSERT_EQ(index["slices"].size(), 2u);
  EXPECT_EQ(index["stacks"].size(), 2u);
  EXPECT_EQ(index["slices"][0]["rpy_deg"], json::parse("[0.0, 0.0, 0.0]"));
  EXPECT_EQ(index["slices"][1]["rpy_deg"], json::parse("[0.0, 0.0, 5.0]"));
  json zero = read_json(s / "a" / index["slices"][0]["files"]["report"].get<std::string>());
  const json yawed = read_json(s / "a" / index["slices"][1]["files"]["report"].get<std::string>());
  EXPECT_NEAR(yawed["slice"]["orientation"][1].get<double>(), -std::sin(5.0 * M_PI / 180.0), 1e-15);
  const auto plain = catena("-q trace marionet-crane --float --z 2 --T 505 -o " + (s / "plain.json").string());
  ASSERT_EQ(plain.code, 0) << plain.err;
  json direct = read_json(s / "plain.json");
  zero.erase("timings");
  direct.erase("timings");
  EXPECT_EQ(zero, direct);
  EXPECT_NE(slurp(s / "a" / "index.csv").find(",0.0 0.0 5.0,"), std::string::npos);
}

TEST(Atlas, BadSpecsAreRefused) {
  const Scratch s;
  const std::string out = (s / "out").string();
  const auto refused = [&](const std::string& text, const std::string& part) {
    const std::string spec = write(s / "spec.json", text);
    expect_input_error(catena("atlas " + spec + " -o " + out, 60), part);
    EXPECT_FALSE(fs::exists(out));
  };
  refused("{", "SPEC");
  refused("[1]", "not a JSON object");
  refused(R"({"z": 2})", "no robots");
  refused(R"({"robots": "marionet-crane", "zz": 2})", "unknown field 'zz'");
  refused(R"({"robots": "no-such-robot"})", "no-such-robot");
  refused(R"({"robots": "marionet-crane", "z": []})", "z is an empty list");
  refused(R"({"robots": "marionet-crane", "z": {"from": 3, "to": 1, "step": 0.5}})", "above to");
  refused(R"({"robots": "marionet-crane", "z": {"from": 1, "to": 3, "step": 0}})", "z.step must be positive");
  refused(R"({"robots": "marionet-crane", "z": {"from": 1, "to": 3}})", "a range is");
  refused(R"({"robots": "marionet-crane", "z": {"from": 1, "to": 3, "step": 1e-9}})", "more than 100000");
  refused(R"({"robots": "marionet-crane", "T": "505"})", "T must be a number");
  refused(R"({"robots": "marionet-crane", "T": -5})", "--T");
  refused(R"({"robots": "marionet-crane", "cables": "rubber"})", "'rubber' is not one of sagging, ideal");
  refused(R"({"robots": "marionet-crane", "z": [2, 2]})", "the same slice");
  refused(R"({"robots": "marionet-crane", "timeout": 0})", "timeout must lie in");
  refused(R"({"robots": "marionet-crane", "rpy_deg": [0, 5]})", "rpy_deg must be [roll, pitch, yaw]");
  refused(R"({"robots": "marionet-crane", "rpy_deg": [[0, 0, 0], [0, 0]]})", "rpy_deg must be [roll, pitch, yaw]");
  refused(R"({"robots": "marionet-crane", "rpy_deg": [0, 0, 400]})", "rpy_deg: angles must lie in");
  const std::string spec = write(s / "spec.json", R"({"robots": "marionet-crane"})");
  write(s / "file", "x");
  expect_input_error(catena("atlas " + spec + " -o " + (s / "file").string(), 60), "not a folder");
  expect_input_error(catena("atlas " + spec + " -o " + (s / "file" / "sub").string(), 60), "is not a folder");
  expect_input_error(catena("atlas " + spec + " -o /proc/catena-atlas", 60), "cannot create folder");  // unwritable
  expect_input_error(catena("atlas " + (s / "none.json").string() + " -o " + out, 60), "none.json");
  expect_input_error(catena("atlas " + spec + " -o " + out + " --threads -1", 60), "--threads");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
