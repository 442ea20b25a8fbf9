// A seeded mutation fuzzer for the two readers of user input: robot files (catena::load_robot's
// parse and robot_from_json) and workspace reports (report_from_json_text). From the committed
// corpus (tests/fuzz/corpus) it derives a fixed number of mutants per seed file, byte-level and
// JSON-level, with a fixed seed: the run is the same every time and bounded by its count, not by
// a clock. Every mutant must be either refused with the reader's documented error on one line, or
// accepted with the reader's guarantees: a robot within the documented ranges, a report that
// writes back to itself. Anything else (another exception, a crash or a sanitizer report under
// the asan preset) fails. CATENA_FUZZ_ITERATIONS=N runs N mutants per seed instead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "catena/report/report.hpp"
#include "catena/robots/json_input.hpp"
#include "catena/robots/robot.hpp"
#include "catena/robots/robot_checks.hpp"
#include "catena/robots/robot_json.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCorpus = fs::path(CATENA_SOURCE_DIR) / "tests" / "fuzz" / "corpus";

int iterations() {
  const char* e = std::getenv("CATENA_FUZZ_ITERATIONS");
  return e ? std::max(1, std::atoi(e)) : 1500;
}

std::vector<std::pair<std::string, std::string>> seeds(const std::string& kind) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::directory_iterator(kCorpus / kind)) {
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    out.push_back({e.path().filename().string(), ss.str()});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Values that break naive readers: extremes, non-numbers, wrong types.
json odd_value(std::mt19937_64& rng) {
  static const std::vector<json> values = {
      json(1e308), json(-1e308), json(1e-320), json(0.0), json(-0.0), json(-1), json(std::int64_t(1) << 62),
      json(std::uint64_t(-1)), json(1e30), json(0.5), json("x"), json(""), json(nullptr), json(true),
      json::array(), json::object(), json::array({1, 2}), json::array({1, 2, 3, 4}), json(7), json(1e-9)};
  return values[rng() % values.size()];
}

// A random node of the document (objects and arrays only when `container`).
json* random_node(json& j, std::mt19937_64& rng, bool container) {
  json* node = &j;
  for (int depth = 0; depth < 8; ++depth) {
    if (!(node->is_object() || node->is_array()) || node->empty() || rng() % 4 == 0) break;
    auto it = node->begin();
    std::advance(it, long(rng() % node->size()));
    if (container && !(it->is_object() || it->is_array())) break;
    node = &*it;
  }
  return node;
}

// One mutation of the text, at the byte level or on the parsed document.
std::string mutate(const std::string& seed, std::mt19937_64& rng) {
  std::string t = seed;
  const auto pos = [&] { return t.empty() ? 0 : std::size_t(rng() % t.size()); };
  switch (rng() % 10) {
    case 0:  // flip a byte
      if (!t.empty()) t[pos()] = char(rng() % 256);
      break;
    case 1: {  // delete a range
      const std::size_t p = pos();
      t.erase(p, std::size_t(rng() % 64));
      break;
    }
    case 2: {  // duplicate a range (repeated keys, repeated elements)
      const std::size_t p = pos();
      const std::string piece = t.substr(p, std::size_t(rng() % 200));
      t.insert(pos(), piece);
      break;
    }
    case 3:  // truncate
      t.resize(pos());
      break;
    case 4: {  // a deep nest somewhere
      const int depth = int(rng() % 3) == 0 ? 100000 : int(rng() % 80);
      const bool arrays = rng() % 2;
      std::string nest;
      for (int k = 0; k < depth; ++k) nest += arrays ? "[" : "{\"k\":";
      nest += "1";
      for (int k = 0; k < depth; ++k) nest += arrays ? "]" : "}";
      t.insert(pos(), nest);
      break;
    }
    default: {  // on the document: replace, remove or add a value, repeat a key
      json j;
      try {
        j = json::parse(seed);
      } catch (const json::exception&) {
        return t;
      }
      for (int m = 1 + int(rng() % 3); m > 0; --m) {
        json* n = random_node(j, rng, false);
        switch (rng() % 5) {
          case 0:
            *n = odd_value(rng);
            break;
          case 1: {
            json* c = random_node(j, rng, true);
            if (c->is_object() && !c->empty()) {
              auto it = c->begin();
              std::advance(it, long(rng() % c->size()));
              c->erase(it.key());
            } else if (c->is_array() && !c->empty()) {
              c->erase(std::size_t(rng() % c->size()));
            }
            break;
          }
          case 2: {
            json* c = random_node(j, rng, true);
            if (c->is_array()) c->push_back(c->empty() ? odd_value(rng) : (*c)[rng() % c->size()]);
            else if (c->is_object()) (*c)["unknown_" + std::to_string(rng() % 3)] = odd_value(rng);
            break;
          }
          case 3:
            if (n->is_number()) *n = n->get<double>() * std::pow(10.0, double(int(rng() % 40) - 20));
            break;
          default: {
            json* c = random_node(j, rng, true);
            if (c->is_array() && c->size() > 1) std::swap((*c)[0], (*c)[rng() % c->size()]);
          }
        }
      }
      t = j.dump(int(rng() % 2) - 1);
      if (rng() % 3 == 0) {  // repeat the first key of the document
        const std::size_t q = t.find('"', 1), e = q == std::string::npos ? q : t.find("\":", q + 1);
        if (q != std::string::npos && e != std::string::npos) {
          const std::size_t comma = t.find_first_of(",}", e);
          if (comma != std::string::npos) t.insert(1, t.substr(q, comma - q) + ",");
        }
      }
    }
  }
  return t;
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

// What the robot reader guarantees of a robot it accepts (docs/robot-file.md, "Checks").
void expect_sane(const catena::Robot& r, const std::string& what) {
  ASSERT_GE(r.n(), 6) << what;
  ASSERT_LE(r.n(), 64) << what;
  ASSERT_EQ(int(r.b.size()), r.n()) << what;
  ASSERT_EQ(int(r.cables.size()), r.n()) << what;
  for (int i = 0; i < r.n(); ++i) {
    ASSERT_TRUE(r.A[i].allFinite() && r.b[i].allFinite() && r.A[i].cwiseAbs().maxCoeff() <= 1e4) << what;
    const catena::Cable& c = r.cables[i];
    if (!c.ideal) {
      ASSERT_TRUE(c.E >= 1e5 && c.E <= 1e13) << what;
      ASSERT_TRUE(c.A0 > 0.0 && c.A0 <= 1.0) << what;
      ASSERT_TRUE(c.mu >= 1e-5 && c.mu <= 1e3) << what;
    }
  }
  ASSERT_TRUE(r.mass >= 1e-3 && r.mass <= 1e7) << what;
  ASSERT_TRUE(r.g >= 0.1 && r.g <= 100.0) << what;
  ASSERT_TRUE(r.tension_limit >= 1e-3 && r.tension_limit <= 1e9 && r.n() * r.tension_limit >= r.mass * r.g) << what;
  ASSERT_EQ(catena::pose_problem(r, {r.slice.start.x(), r.slice.start.y(), r.slice.z}, r.slice.rpy), "") << what;
}

TEST(FuzzReaders, RobotFiles) {
  std::mt19937_64 rng(20240521);
  int accepted = 0, refused = 0;
  for (const auto& [name, text] : seeds("robots")) {
    for (int k = 0; k < iterations(); ++k) {
      const std::string t = mutate(text, rng);
      const std::string what = name + " mutant " + std::to_string(k);
      try {
        const catena::Robot r = catena::robot_from_json(catena::io::parse_json(t), name);
        expect_sane(r, what);
        ++accepted;
      } catch (const catena::io::InputFileError& e) {
        ASSERT_TRUE(one_line(e.what())) << what << ": " << e.what();
        ++refused;
      } catch (const catena::RobotFileError& e) {
        ASSERT_TRUE(one_line(e.what())) << what << ": " << e.what();
        ASSERT_EQ(std::string(e.what()).rfind(name + ": ", 0), 0u) << what << ": " << e.what();
        ++refused;
      } catch (const std::exception& e) {
        FAIL() << what << ": an undocumented " << typeid(e).name() << ": " << e.what() << "\n" << t.substr(0, 2000);
      }
    }
  }
  // The mutator must exercise both outcomes, or it tests nothing.
  EXPECT_GT(accepted, iterations() / 20);
  EXPECT_GT(refused, iterations());
}

TEST(FuzzReaders, Reports) {
  std::mt19937_64 rng(20240522);
  int accepted = 0, refused = 0;
  for (const auto& [name, text] : seeds("reports")) {
    for (int k = 0; k < iterations(); ++k) {
      const std::string t = mutate(text, rng);
      const std::string what = name + " mutant " + std::to_string(k);
      try {
        const catena::workspace::Report r = catena::workspace::report_from_json_text(t);
        // What it accepts it writes back to the same report.
        const std::string once = catena::workspace::to_json_text(r);
        ASSERT_EQ(catena::workspace::to_json_text(catena::workspace::report_from_json_text(once)), once) << what;
        ++accepted;
      } catch (const std::runtime_error& e) {
        ASSERT_TRUE(one_line(e.what())) << what << ": " << e.what();
        ++refused;
      } catch (const std::exception& e) {
        FAIL() << what << ": an undocumented " << typeid(e).name() << ": " << e.what() << "\n" << t.substr(0, 2000);
      }
    }
  }
  EXPECT_GT(accepted, iterations() / 20);
  EXPECT_GT(refused, iterations());
}

}  // namespace
