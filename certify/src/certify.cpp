#include "catena/certify/certify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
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

// The bound a report states for a piece: its proven bound h rounded up to two significant digits
// (at least 1e-9 m).
double stated_hausdorff(double h) {
  h = std::max(h, 1e-9);
  // m 10^e with m of two digits: the quotient by an exact power of ten is the double nearest to
  // it, which prints as those two digits.
  const int e = int(std::floor(std::log10(h))) - 1;
  const auto value = [e](double m) { return e < 0 ? m / std::pow(10.0, -e) : m * std::pow(10.0, e); };
  double m = std::ceil(h / std::pow(10.0, e));
  while (!(value(m) >= h)) m += 1.0;
  return value(m);
}

// A report is called certified only when verify/, which trusts nothing the tracer proved,
// accepts every item of it and the report as a whole (verify/certificate.hpp); otherwise it goes
// out marked uncertified, with the count refused.
void certify_by_verify(Report& rep, const Robot& robot, const VerifyOptions& options) {
  VerifyOptions vo = options;
  vo.robot = &robot;
  vo.state_hausdorff = true;
  const auto t0 = std::chrono::steady_clock::now();
  const VerificationResult v = verify_certificate(rep, vo);
  // Each certified piece states its proven bound; `catena verify` proves it again from the report.
  std::map<int, workspace::Arc*> by_id;
  for (workspace::Arc& a : rep.arcs) by_id[a.id] = &a;
  for (const ItemResult& it : v.items)
    if (it.kind == ItemKind::piece && it.certified)
      if (workspace::Arc* a = by_id.count(it.arc) ? by_id[it.arc] : nullptr;
          a && it.index >= 0 && std::size_t(it.index) + 1 < a->vertices.size() && a->vertices[it.index].hausdorff == 0.0)
        a->vertices[it.index].hausdorff = stated_hausdorff(it.hausdorff);
  rep.timings["verify"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.counts["verified_items"] = v.certified + v.not_certified;
  rep.counts["verified_certified"] = v.certified;
  rep.counts["verified_not_certified"] = v.not_certified;
  // Per kind (vertex, piece, end_point, crossing, arc, border, ...): what a reader of the report
  // needs to see which part of it verify could not prove.
  for (const auto& [kind, cn] : v.by_kind) {
    const std::string k = to_string(kind);
    rep.counts["verified_" + k] = cn.first;
    rep.counts["verified_" + k + "_refused"] = cn.second;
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
