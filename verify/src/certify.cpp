#include "catena/verify/certify.hpp"

#include <chrono>
#include <sstream>

#include "catena/verify/certificate.hpp"
#include "catena/workspace/redundant.hpp"

namespace catena::verify {

using workspace::Report;

void check_options(const VerifyOptions& o) {
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads must lie in 1..256");
  if (o.precision != 53 && o.precision != 113 && o.precision != 256)
    throw InputError("--precision must be 53, 113 or 256 (got " + std::to_string(o.precision) + ")");
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) throw InputError("--tolerance must be in (0, 1)");
  if (!(o.max_tolerance > 0.0 && o.max_tolerance < 1.0)) throw InputError("--max-tolerance must be in (0, 1)");
  if (!(o.max_hausdorff >= 0.0)) throw InputError("--max-hausdorff must be >= 0");
  if (o.max_bisections < 0 || o.max_bisections > 20)
    throw InputError("--max-bisections must be in 0..20 (got " + std::to_string(o.max_bisections) + ")");
}

// A report is called certified only when verify/, which trusts nothing the tracer proved,
// accepts every item of it and the report as a whole (verify/certificate.hpp); otherwise it goes out marked uncertified, with the count refused.
void certify_by_verify(Report& rep, const Robot& robot, const VerifyOptions& options) {
  VerifyOptions vo = options;
  vo.robot = &robot;
  const auto t0 = std::chrono::steady_clock::now();
  const VerificationResult v = verify_certificate(rep, vo);
  rep.timings["verify"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.counts["verified_items"] = v.certified + v.not_certified;
  rep.counts["verified_certified"] = v.certified;
  rep.counts["verified_not_certified"] = v.not_certified;
  // Per kind (vertex, piece, end_point, crossing, arc, border, ...): what a reader of the report
  // needs to see which part of it verify could not prove.
  for (const auto& [kind, cn] : v.by_kind) {
    rep.counts["verified_" + kind] = cn.first;
    rep.counts["verified_" + kind + "_refused"] = cn.second;
  }
  if (!v.all_certified()) {
    rep.slice.certified = false;
    rep.notes.push_back("verify refused " + std::to_string(v.not_certified) + " of " +
                        std::to_string(v.certified + v.not_certified) +
                        " items (catena verify lists them): the report is not certified");
  } else {
    std::ostringstream os;
    os << "verify (double intervals) certified all " << v.certified
       << " items; Hausdorff bound of the polygon to the true border " << v.hausdorff << " m";
    rep.notes.push_back(os.str());
  }
}

void verify_or_note(Report& rep, const Robot& robot, const VerifyOptions& options) {
  try {
    certify_by_verify(rep, robot, options);
  } catch (const InputError& e) {
    rep.slice.certified = false;  // verify cannot re-prove it: the report is not called certified
    rep.notes.push_back(std::string("not verified: ") + e.what());
  }
}

Report trace(const Robot& robot, const workspace::TraceOptions& o) {
  const bool redundant = workspace::is_redundant(robot);  // n > 6: paper section IV
  Report rep;
  try {
    rep = redundant ? workspace::trace_redundant(robot, o) : workspace::trace(robot, o);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (rep.slice.certified) {
    VerifyOptions vo;
    vo.threads = o.threads;
    vo.progress = o.progress;
    vo.cancelled = o.cancelled;
    if (redundant)
      verify_or_note(rep, robot, vo);
    else
      certify_by_verify(rep, robot, vo);
  }
  return rep;
}

}  // namespace catena::verify
