// catena verify REPORT -o verified.json: re-proves every item of a workspace report, and the report
// as a whole, from the robot file alone (verify/certificate.hpp); given a paving, every cell. Exit 0 when everything is certified (or --allow-uncertain),
// 1 when something is not, 2 for bad input.
#include <cstdio>
#include <optional>

#include "catena/certify/certify.hpp"
#include "catena/report/paving.hpp"
#include "catena/report/report.hpp"
#include "catena/robots/json_input.hpp"
#include "catena/verify/certificate.hpp"
#include "catena/verify/json.hpp"
#include "catena/verify/paving.hpp"
#include "command.hpp"
#include "common.hpp"
#include "output.hpp"

namespace catena::app {

namespace {
std::string read_text(const std::string& path) {
  try {
    return catena::io::read_input_file(path, std::size_t(1) << 30);
  } catch (const catena::io::InputFileError& e) {
    throw InputError(e.what());
  }
}
}  // namespace

catena::workspace::Report read_report(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return catena::workspace::report_from_json_text(text);
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

// A report never names the paving's schema; a file that is neither is left to the report reader.
bool is_paving(const std::string& path) { return read_text(path).find("\"catena-paving/") != std::string::npos; }

catena::workspace::Paving read_paving(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return catena::workspace::paving_from_json_text(text);
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace catena::app

namespace {

using catena::app::InputError;

struct VerifyArgs {
  std::string report, output, robot;
  int precision = 53, threads = 1;
  bool allow_uncertain = false, hansen_sengupta = false, no_pieces = false;
  double tolerance = 1e-9, max_tolerance = 1e-8, max_hausdorff = 0.0;
  int max_bisections = catena::verify::VerifyOptions{}.max_bisections;
};

// A paving: every cell proven again (verify/paving.hpp). Exit 0 when every cell and the window
// are proven, 1 otherwise.
int run_verify_paving(const VerifyArgs& a, const catena::verify::VerifyOptions& o,
                      std::optional<catena::app::OutputFile>& out) {
  const catena::workspace::Paving p = catena::app::read_paving(a.report);
  catena::verify::PavingVerification v;
  try {
    v = catena::verify::verify_paving(p, o);
  } catch (const catena::verify::InputError& e) {
    throw InputError(e.what());
  }
  nlohmann::json j{{"schema", "catena-paving-verification/1"},
                   {"inside", v.inside},
                   {"outside", v.outside},
                   {"undecided", v.undecided},
                   {"window_proven", v.window_proven},
                   {"all_proven", v.all_proven()}};
  j["refused"] = nlohmann::json::array();
  for (const auto& r : v.refused) j["refused"].push_back({{"cell", r.index}, {"reason", r.reason}});
  if (!v.window_proven) j["window_reason"] = v.window_reason;
  if (out) catena::app::commit({{&*out, j.dump(1) + "\n"}});
  std::printf("cells proven: %ld inside, %ld outside; %ld undecided; %zu refused\n", v.inside, v.outside, v.undecided,
              v.refused.size());
  if (!v.window_proven) std::printf("window not proven: %s\n", v.window_reason.c_str());
  for (std::size_t k = 0; k < v.refused.size() && k < 10; ++k)
    std::printf("refused: cell %ld: %s\n", v.refused[k].index, v.refused[k].reason.c_str());
  if (v.refused.size() > 10) std::printf("(%zu more refused, reasons in the output)\n", v.refused.size() - 10);
  return v.all_proven() || a.allow_uncertain ? 0 : 1;
}

int run_verify(const VerifyArgs& a) {
  std::optional<catena::app::OutputFile> out;  // refused before the work, not after
  if (!a.output.empty()) out.emplace(a.output);
  catena::verify::VerifyOptions o;
  o.precision = a.precision;
  o.threads = a.threads;
  o.hansen_sengupta = a.hansen_sengupta;
  o.tolerance = a.tolerance;
  o.max_tolerance = a.max_tolerance;
  o.max_hausdorff = a.max_hausdorff;
  o.max_bisections = a.max_bisections;
  o.pieces = !a.no_pieces;
  o.robot_file = a.robot;
  o.progress = [](const std::string& stage, const std::string& msg) { catena::app::progress(stage, msg); };
  try {
    catena::verify::check_options(o);
  } catch (const catena::verify::InputError& e) {
    throw InputError(e.what());
  }
  if (catena::app::is_paving(a.report)) return run_verify_paving(a, o, out);
  const catena::workspace::Report rep = catena::app::read_report(a.report);
  catena::verify::VerificationResult res;
  try {
    res = catena::verify::verify_certificate(rep, o);
  } catch (const catena::verify::InputError& e) {
    throw InputError(e.what());
  }
  if (out) catena::app::commit({{&*out, catena::verify::to_json(res).dump(1) + "\n"}});
  catena::app::progress("verify", std::to_string(res.certified) + " of " + std::to_string(res.items.size()) +
                                      " items certified, Hausdorff bound " + std::to_string(res.hausdorff) + " m");
  std::printf("%-16s %10s %14s\n", "kind", "certified", "not certified");
  for (const auto& [kind, n] : res.by_kind) std::printf("%-16s %10d %14d\n", to_string(kind), n.first, n.second);
  // What was proven beyond the kind (border items: lengths outer / inside / undecided; event
  // vertices; points proven in a larger box), then the refusals.
  int noted = 0, retried = 0;
  for (const auto& it : res.items) {
    if (!it.certified || it.note.empty()) continue;
    const bool show = it.kind == catena::verify::ItemKind::border || it.note.rfind("event vertex", 0) == 0;
    retried += it.tolerance > a.tolerance;
    if (show && noted++ < 20)
      std::printf("certified: %s arc %d index %d: %s\n", to_string(it.kind), it.arc, it.index, it.note.c_str());
  }
  if (noted > 20) std::printf("(%d more certified items with a note in the output)\n", noted - 20);
  if (retried > 0) std::printf("%d point items proven only in a box larger than --tolerance (see their note)\n", retried);
  int shown = 0, bad = 0;
  for (const auto& it : res.items) {
    if (it.certified) continue;
    ++bad;
    if (shown++ < 10)
      std::printf("not certified: %s arc %d index %d: %s\n", to_string(it.kind), it.arc, it.index, it.reason.c_str());
  }
  if (bad > 10) std::printf("(%d more not certified, reasons in the output)\n", bad - 10);
  return res.all_certified() || a.allow_uncertain ? 0 : 1;
}

const bool registered = catena::app::register_command({
    "verify", "prove every item of a workspace report again, from the robot file alone",
    [](catena::app::Options& sub) -> std::function<int()> {
      auto a = std::make_shared<VerifyArgs>();
      sub.option("report", a->report, "report.json written by catena trace, or paving.json by catena pave").required();
      sub.option("-o,--output", a->output, "verified.json (written atomically)");
      sub.option("--robot", a->robot, "robot file (default: robots/<name>.json of the report's robot)");
      sub.option("--precision", a->precision, "53 (double intervals), 113 or 256 (MPFR bits)");
      sub.option("--threads", a->threads, "OpenMP threads");
      sub.option("--tolerance", a->tolerance, "box radius relative to each reported number (default 1e-9)");
      sub.option("--max-tolerance", a->max_tolerance,
                 "a point refused at --tolerance is retried at 10x, 100x... up to this (default 1e-8)");
      sub.option("--max-hausdorff", a->max_hausdorff, "refuse pieces whose Hausdorff bound exceeds this [m]");
      sub.option("--max-bisections", a->max_bisections, "bisections of a piece's parameter range before it is refused").show_default();
      sub.flag("--hansen-sengupta", a->hansen_sengupta, "Hansen-Sengupta instead of Krawczyk for point items");
      sub.flag("--no-pieces", a->no_pieces, "verify vertices and points only (arcs then stay uncertified)");
      sub.flag("--allow-uncertain", a->allow_uncertain, "exit 0 even when something is not certified");
      return [a] { return run_verify(*a); };
    }});

}  // namespace
