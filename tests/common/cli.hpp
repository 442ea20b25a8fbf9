// Running the catena command as a user runs it, for the tests of its behaviour: exit code,
// stdout, stderr. Every run is bounded by `timeout` (a run that would not end fails the test
// with code 124 instead of hanging the suite).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace catena::test {

// A folder of its own for each test (named after the test and the process), removed at the end.
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = std::filesystem::temp_directory_path() /
          ("catena-" + std::string(t->test_suite_name()) + "-" + std::to_string(::getpid()) + "-" + t->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return dir / name; }
  std::vector<std::string> files() const {
    std::vector<std::string> v;
    for (const auto& e : std::filesystem::directory_iterator(dir)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
};

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `catena <args>` through the shell (args may hold redirections), at most `seconds` long;
// `launcher` runs it (mpirun -n 2).
inline CliRun catena(const std::string& args, int seconds = 600, const std::string& launcher = "") {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("catena-cli-" + std::to_string(::getpid()));
  const std::string cmd = "timeout -s KILL " + std::to_string(seconds) + " " + launcher + " " CATENA_BINARY_DIR "/apps/catena " + args +
                          " >" + tmp.string() + ".out 2>" + tmp.string() + ".err";
  CliRun r;
  const int status = std::system(cmd.c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(tmp.string() + ".out");
  r.err = slurp(tmp.string() + ".err");
  fs::remove(tmp.string() + ".out");
  fs::remove(tmp.string() + ".err");
  return r;
}

// Bad input: exit code 2, one line "catena: error: ..." on stderr holding `part`, nothing on stdout.
inline void expect_input_error(const CliRun& r, const std::string& part) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("catena: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace catena::test
