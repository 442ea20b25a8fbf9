#include "catena/verify/verify.hpp"
#include "catena/verify/json.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "items.hpp"

namespace catena::verify {

namespace fs = std::filesystem;

const char* to_string(ItemKind k) {
  switch (k) {
    case ItemKind::vertex: return "vertex";
    case ItemKind::piece: return "piece";
    case ItemKind::end_point: return "end_point";
    case ItemKind::crossing: return "crossing";
    case ItemKind::singular_point: return "singular_point";
    case ItemKind::arc: return "arc";
    case ItemKind::border: return "border";
    case ItemKind::topology: return "topology";
    case ItemKind::region: return "region";
    case ItemKind::regions: return "regions";
    case ItemKind::branches: return "branches";
  }
  return "?";
}

Robot robot_for_report(const workspace::Report& report, const VerifyOptions& options) {
  return robot_for_name(report.robot, options, "report");
}

Robot robot_for_name(const std::string& robot, const VerifyOptions& options, const std::string& what) {
  if (options.robot) return *options.robot;
  fs::path file = options.robot_file;
  if (file.empty()) {
    std::string name = robot;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    file = fs::path(CATENA_ROBOTS_DIR) / (name + ".json");
    if (!fs::exists(file))
      throw InputError("the " + what + "'s robot '" + robot + "' has no shipped robot file (" + file.string() +
                       "); give it with --robot");
  }
  if (!fs::exists(file)) throw InputError("robot file " + file.string() + " does not exist");
  try {
    return load_robot(file);
  } catch (const RobotFileError& e) {
    throw InputError(e.what());
  }
}

CdprModel model_for_report(const workspace::Report& report, const Robot& robot) {
  return model_for_slice(report.slice, report.cables, report.anchors, robot, "report");
}

CdprModel model_for_slice(const workspace::Slice& s, int cables, const std::vector<std::array<double, 3>>& anchors,
                          const Robot& robot_in, const std::string& what) {
  if (cables != robot_in.n())
    throw InputError("the " + what + " has " + std::to_string(cables) + " cables and the robot file " +
                     std::to_string(robot_in.n()));
  if (cables != 6 && cables != 8)
    throw InputError("verify handles " + what + "s of 6 or 8 cables, not " + std::to_string(cables));
  if (anchors.size() != std::size_t(robot_in.n()))
    throw InputError("the " + what + "'s anchors do not match the robot file (count)");
  for (int i = 0; i < robot_in.n(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(anchors[i][k] - robot_in.A[i](k)) <= 1e-9 * (1.0 + std::fabs(robot_in.A[i](k)))))
        throw InputError("the " + what + "'s anchor A_" + std::to_string(i + 1) + " differs from the robot file " +
                         robot_in.file.string());
  if (!(std::isfinite(s.z) && std::isfinite(s.T) && s.T > 0.0))
    throw InputError(what + ": slice z or T is not a finite positive number");
  Robot robot = robot_in;
  if (s.model == workspace::CableModel::ideal)
    for (Cable& c : robot.cables) c.ideal = true;
  CdprModel m(robot, Eigen::Vector3d::Zero());
  // The report's orientation, as the tracer used it.
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = s.orientation[3 * r + c];
  if (!R.allFinite() || (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9)
    throw InputError(what + ": slice.orientation is not a rotation matrix");
  m.R = R;
  for (int i = 0; i < m.n(); ++i) m.r[i] = R * m.b[i];
  m.m_ext = (R * m.com).cross(m.f_ext);
  return m;
}

VerificationResult verify_report(const workspace::Report& report, const VerifyOptions& options) {
  if (options.precision != 53 && (options.precision < 53 || options.precision > 4096))
    throw InputError("unknown precision " + std::to_string(options.precision) + " (53, or MPFR bits from 54 to 4096, e.g. 113, 256)");
  if (!(options.tolerance > 0.0) || !(options.absolute >= 0.0)) throw InputError("the tolerance must be positive");
  if (!(options.max_tolerance > 0.0 && options.max_tolerance < 1.0))
    throw InputError("the largest retry tolerance must lie in (0, 1)");
  const Robot robot = robot_for_report(report, options);
  detail::Context ctx;
  ctx.report = &report;
  ctx.model = model_for_report(report, robot);
  ctx.z = report.slice.z;
  ctx.opt = options;
  ctx.method = options.hansen_sengupta ? RootTestMethod::HansenSengupta : RootTestMethod::Krawczyk;
  ctx.mpfr_bits = options.precision == 53 ? 0 : options.precision;
  const workspace::Slice& s = report.slice;
  const int n = ctx.model.n();
  if (s.model == workspace::CableModel::ideal && s.T == workspace::kSlackTension)
    throw InputError("report: an ideal slice with T = 1 N has its tension bound at the slack bound");
  ctx.constraints = workspace::slice_constraints(s, n);

  VerificationResult res;
  res.precision = options.precision;
  res.method = options.hansen_sengupta ? "hansen-sengupta" : "krawczyk";
  if (n == 8)
    (ctx.mpfr_bits == 0 ? detail::run_items_8 : detail::run_items_mpfr_8)(ctx, res.items);
  else
    (ctx.mpfr_bits == 0 ? detail::run_items : detail::run_items_mpfr)(ctx, res.items);
  for (const ItemResult& it : res.items) {
    auto& k = res.by_kind[it.kind];
    if (it.certified) {
      ++res.certified;
      ++k.first;
    } else {
      ++res.not_certified;
      ++k.second;
    }
    if (it.kind == ItemKind::arc && it.certified) res.hausdorff = std::max(res.hausdorff, it.hausdorff);
  }
  return res;
}

nlohmann::json to_json(const VerificationResult& r) {
  using nlohmann::json;
  json by = json::object();
  for (const auto& [kind, n] : r.by_kind) by[to_string(kind)] = {{"certified", n.first}, {"not_certified", n.second}};
  json items = json::array();
  for (const ItemResult& it : r.items) {
    json j = {{"kind", to_string(it.kind)},
              {"arc", it.arc >= 0 ? json(it.arc) : json(nullptr)},
              {"index", it.index},
              {"status", it.certified ? "certified" : "not certified"},
              {"reason", it.reason},
              {"note", it.note},
              {"radius", it.radius},
              {"radius_q", it.radius_q},
              {"x", it.x},
              {"y", it.y}};
    if (it.tolerance > 0.0) j["tolerance"] = it.tolerance;
    if (it.kind == ItemKind::piece || it.kind == ItemKind::arc) {
      j["hausdorff"] = it.hausdorff;
      j["boxes"] = it.boxes;
    }
    items.push_back(std::move(j));
  }
  return {{"summary",
           {{"items", r.items.size()},
            {"certified", r.certified},
            {"not_certified", r.not_certified},
            {"by_kind", by},
            {"precision", r.precision},
            {"method", r.method},
            {"hausdorff", r.hausdorff}}},
          {"items", items}};
}

}  // namespace catena::verify
