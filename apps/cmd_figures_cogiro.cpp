// Fig. 7, 8 and 9 of the paper (section IV-C, COGIRO: z = 2 m, T = 470 N, start (0, 0), R = I)
// for robots/cogiro.json (Table II as printed) and robots/cogiro-calibrated.json, called by
// `catena figures --paper` (cmd_figures.cpp). The traces are certified (Kantorovich steps, about
// 15 s for the sagging slice) and then re-proven by verify/; the titles say what verify proved.
// cogiro.json has no pose of the slice with a tension margin <= T = 470 N: its workspace is
// empty, so its Fig. 7-9 are maps of the margin (sagging and ideal cables) with the T level and
// the smallest margin found, instead of borders.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <chrono>
#include <fstream>

#include "catena/robots/ik.hpp"
#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/workspace/redundant.hpp"
#include "command.hpp"
#include "output.hpp"
#include "common.hpp"

namespace catena::app {

namespace {

namespace fs = std::filesystem;

void plot_redundant(const std::vector<std::string>& args) {
  fs::path script;
#ifdef CATENA_ROBOTS_DIR
  script = fs::path(CATENA_ROBOTS_DIR).parent_path() / "scripts" / "plot_redundant.py";
#endif
  if (script.empty() || !fs::exists(script)) throw InputError("cannot find scripts/plot_redundant.py");
  std::string cmd = (fs::exists("/usr/bin/python3") ? "/usr/bin/python3 '" : "python3 '") + script.string() + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " --also svg,pdf";  // every figure of the paper in the three formats
  if (std::system(cmd.c_str()) != 0) throw InputError("the plot script failed: " + cmd);
}

workspace::TraceOptions cogiro_options(const Robot& r, const std::string& label) {
  workspace::TraceOptions o;
  o.z = r.slice.z;
  o.rpy = r.slice.rpy;
  o.T = r.tension_limit;
  o.start_x = r.slice.start.x();
  o.start_y = r.slice.start.y();
  o.progress = [label](const std::string& stage, const std::string& msg) { progress(label + " " + stage, msg); };
  return o;
}

// A start pose inside the workspace: the grid point (0.5 m) with the smallest min-max tension.
bool find_start(const Robot& r, double T, double& x, double& y, double& best) {
  const CdprModel m(r);
  best = INFINITY;
  for (double gx = -6.0; gx <= 6.0; gx += 0.5)
    for (double gy = -4.5; gy <= 4.5; gy += 0.5) {
      try {
        const double t = solve_ik(m, Eigen::Vector3d(gx, gy, r.slice.z)).max_tension;
        if (t < best) best = t, x = gx, y = gy;
      } catch (const std::exception&) {
      }
    }
  return best <= T;
}

// The tension margin (sagging: Ipopt min-max of H_j; ideal: the LP) on a grid of the slice,
// warm-started along each row, and the smallest sagging margin refined by a pattern search.
struct MarginMap {
  std::vector<double> xs, ys;
  std::vector<std::vector<double>> sag, ideal;  // [iy][ix], NaN where not computed
  double min_x = 0, min_y = 0, min_margin = INFINITY;
  double seconds = 0;
};

MarginMap margin_map(const Robot& r, double step, const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  const CdprModel m(r);
  MarginMap mm;
  double ax = 0, ay = 0;
  for (int i = 0; i < r.n(); ++i) {
    ax = std::max(ax, std::fabs(m.A[i].x()));
    ay = std::max(ay, std::fabs(m.A[i].y()));
  }
  for (double x = -std::floor(ax / step) * step; x <= ax + 1e-9; x += step) mm.xs.push_back(x);
  for (double y = -std::floor(ay / step) * step; y <= ay + 1e-9; y += step) mm.ys.push_back(y);
  auto sag_at = [&](double x, double y, std::vector<double>& q0) {
    TensionMarginOptions to;
    to.q0 = q0;
    TensionMargin tm = tension_margin(m, Eigen::Vector3d(x, y, r.slice.z), to);
    if (!tm.ok && !q0.empty()) tm = tension_margin(m, Eigen::Vector3d(x, y, r.slice.z));  // cold start
    if (!tm.ok) return double(NAN);
    q0 = tm.q;
    return tm.margin;
  };
  for (std::size_t iy = 0; iy < mm.ys.size(); ++iy) {
    std::vector<double> q0, rs, ri;
    for (double x : mm.xs) {
      const double s = sag_at(x, mm.ys[iy], q0);
      if (!std::isfinite(s)) q0.clear();
      rs.push_back(s);
      const IdealMargin im = ideal_margin(m, Eigen::Vector3d(x, mm.ys[iy], r.slice.z));
      ri.push_back(im.ok ? im.margin : NAN);
      if (s < mm.min_margin) mm.min_margin = s, mm.min_x = x, mm.min_y = mm.ys[iy];
    }
    mm.sag.push_back(rs);
    mm.ideal.push_back(ri);
    progress(label + " margin map", std::to_string(iy + 1) + "/" + std::to_string(mm.ys.size()) + " rows");
  }
  // Pattern search from the grid minimum (local: the map is what the figure shows).
  std::vector<double> q0;
  for (double h = 0.5 * step; h >= 1e-3; h *= 0.5) {
    bool moved = true;
    while (moved) {
      moved = false;
      const std::pair<double, double> moves[4] = {{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}};
      for (const auto& [dx, dy] : moves) {
        const double s = sag_at(mm.min_x + dx, mm.min_y + dy, q0);
        if (s < mm.min_margin) {
          mm.min_margin = s, mm.min_x += dx, mm.min_y += dy;
          moved = true;
        }
      }
    }
  }
  mm.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return mm;
}

std::string margin_json(const Robot& r, const MarginMap& mm, double T) {
  auto arr = [](const std::vector<double>& v) {
    std::ostringstream o;
    o.precision(10);
    o << "[";
    for (std::size_t k = 0; k < v.size(); ++k) o << (k ? "," : "") << (std::isfinite(v[k]) ? v[k] : -1.0);
    return o.str() + "]";
  };
  std::ostringstream o;
  o.precision(10);
  o << "{\"robot\": \"" << r.name << "\", \"z\": " << r.slice.z << ", \"T\": " << T
    << ", \"note\": \"tension margins [N]: sagging = Ipopt min-max of the tension at B over the IK variety "
       "(local minima, not certified), ideal = the ideal-cable LP; -1 where not computed\", \"x\": "
    << arr(mm.xs) << ", \"y\": " << arr(mm.ys) << ", \"sagging\": [";
  for (std::size_t k = 0; k < mm.sag.size(); ++k) o << (k ? "," : "") << arr(mm.sag[k]);
  o << "], \"ideal\": [";
  for (std::size_t k = 0; k < mm.ideal.size(); ++k) o << (k ? "," : "") << arr(mm.ideal[k]);
  o << "], \"min\": {\"x\": " << mm.min_x << ", \"y\": " << mm.min_y << ", \"margin\": " << mm.min_margin
    << "}, \"anchors\": [";
  for (int i = 0; i < r.n(); ++i) o << (i ? "," : "") << "[" << r.A[i].x() << "," << r.A[i].y() << "]";
  o << "], \"seconds\": " << mm.seconds << "}\n";
  return o.str();
}

// What verify proved of a trace, for titles and the table.
std::string proven(const workspace::Report& rep) {
  const auto n = rep.counts.find("verified_items");
  if (n == rep.counts.end()) return "not verified";
  const long bad = rep.counts.at("verified_not_certified");
  if (bad == 0) return "certified (verify: all " + std::to_string(n->second) + " items)";
  std::string by;  // which kinds were refused, e.g. "2 border, 17 vertex"
  for (const auto& [key, count] : rep.counts) {
    const std::string suffix = "_refused";
    if (count == 0 || key.rfind("verified_", 0) != 0 || key.size() <= suffix.size() + 9 ||
        key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    by += (by.empty() ? "" : ", ") + std::to_string(count) + " " + key.substr(9, key.size() - 9 - suffix.size());
  }
  return "not certified (verify refused " + std::to_string(bad) + " of " + std::to_string(n->second) + " items" +
         (by.empty() ? "" : ": " + by) + ")";
}

double timing(const workspace::Report& rep, const char* stage) {
  const auto t = rep.timings.find(stage);
  return t == rep.timings.end() ? 0.0 : t->second;
}

void row(std::ostringstream& table, const std::string& name, const workspace::Report& rep) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-34s%9.3f%9.3f%9.3f%9.3f%9.3f%9.3f%9.3f%9.3f%6ld%6ld%7ld%9.2f\n", name.c_str(),
                timing(rep, "extremal"), timing(rep, "continuation"), timing(rep, "completion"),
                timing(rep, "stationary"), timing(rep, "crossings"), timing(rep, "regions"), timing(rep, "total"),
                timing(rep, "verify"), rep.counts.at("arcs"), rep.counts.at("end_points"), rep.counts.at("outer_arcs"),
                rep.union_area);
  std::string line = buf;
  line.pop_back();  // the newline
  table << line << "  " << proven(rep) << "\n";
}

}  // namespace

// Writes fig7*.png, fig8*.png, fig9*.png and the reports into dir; returns the timing table.
std::string cogiro_figures(const fs::path& dir, int verify_threads) {
  std::ostringstream table, notes;
  table << "COGIRO (certified traces, each re-proven by verify)\n"
        << "stage times [s]; total is the trace's (verify not included), one thread; verify on " +
               std::to_string(verify_threads) + " thread(s)\n"
        << "report                             extremal    cont.    compl.    stat.   cross.  regions    total   verify  arcs  ends  outer  area[m2]  what verify proved\n";
  for (const std::string name : {"cogiro-calibrated", "cogiro"}) {
    const Robot r = load_robot(resolve_robot(name));
    workspace::TraceOptions o = cogiro_options(r, name);
    std::string where = "";
    workspace::Report sag;
    try {
      sag = workspace::trace_redundant(r, o);
    } catch (const std::invalid_argument& e) {
      double x = 0, y = 0, best = 0;
      notes << name << ": " << e.what() << "\n";
      if (!find_start(r, o.T, x, y, best)) {
        // The workspace of the slice is empty: the figures show the margin instead.
        const MarginMap mm = margin_map(r, 0.5, name);
        const fs::path mp = dir / (name + "-margin.json");
        write_file_atomically(mp, margin_json(r, mm, o.T));
        char what[320];
        std::snprintf(what, sizeof what, "%s.json%s, z = 2 m: no pose has a margin <= T = %g N "
                      "(workspace empty); smallest margin %.1f N at (%.2f, %.2f)", name.c_str(),
                      name == "cogiro" ? " (Table II as printed)" : "", o.T, mm.min_margin, mm.min_x, mm.min_y);
        plot_redundant({"margin", mp.string(), (dir / "fig7-table2.png").string(), "--title",
                        std::string("Fig. 7: tension margin, ") + what});
        plot_redundant({"margin", mp.string(), (dir / "fig8-table2.png").string(), "--zoom=-4,-2,1.5", "--title",
                        std::string("Fig. 8: tension margin around (-4, -2), ") + what});
        plot_redundant({"margin-ideal", mp.string(), (dir / "fig9-table2.png").string(), "--title",
                        std::string("Fig. 9: ideal against sagging margins, ") + what});
        notes << name << ": no pose of the 0.5 m grid of the slice has a min-max tension <= T (smallest " << best
              << " N at (" << x << ", " << y << ")); on the margin grid (0.5 m, warm-started Ipopt) refined by a pattern search the smallest "
              << "margin is " << mm.min_margin << " N at (" << mm.min_x << ", " << mm.min_y
              << "): the T = 470 N workspace is empty. Fig. 7-9 for it are margin maps (" << mm.seconds
              << " s, not certified)\n";
        char buf[256];
        std::snprintf(buf, sizeof buf, "%-34s%9s%9s%9s%9s%9s%9s%9.3f%9s%6s%6s%7s%9.2f\n", (name + " margin map").c_str(),
                      "-", "-", "-", "-", "-", "-", mm.seconds, "-", "-", "-", "-", 0.0);
        table << buf;
        continue;
      }
      notes << name << ": traced instead from (" << x << ", " << y << "), min-max tension " << best << " N\n";
      o.start_x = x;
      o.start_y = y;
      where = " (start " + std::to_string(x).substr(0, 5) + ", " + std::to_string(y).substr(0, 5) + ")";
      sag = workspace::trace_redundant(r, o);
    }
    verify_or_note(sag, r, verify_threads);
    const fs::path sp = dir / (name + ".json");
    write_file_atomically(sp, workspace::to_json_text(sag));
    workspace::TraceOptions oi = o;
    oi.ideal = true;
    workspace::Report ide;
    bool have_ideal = true;
    try {
      ide = workspace::trace_redundant(r, oi);
    } catch (const std::invalid_argument& e) {
      notes << name << " (ideal cables): " << e.what() << "\n";
      have_ideal = false;
    }
    if (have_ideal) verify_or_note(ide, r, verify_threads);
    const fs::path ip = dir / (name + "-ideal.json");
    if (have_ideal) write_file_atomically(ip, workspace::to_json_text(ide));
    const std::string tag = name == "cogiro" ? "-table2" : "";
    const std::string what = name + where + ", T = 470 N, z = 2 m, " + proven(sag);
    plot_redundant({"fig7", sp.string(), (dir / ("fig7" + tag + ".png")).string(), "--title",
                    "Fig. 7: workspace border, " + what});
    plot_redundant({"fig8", sp.string(), (dir / ("fig8" + tag + ".png")).string(), "--zoom=-4,-2,1.5", "--title",
                    "Fig. 8: detail around (-4, -2), " + what});
    if (have_ideal)
      plot_redundant({"fig9", sp.string(), ip.string(), (dir / ("fig9" + tag + ".png")).string(), "--title",
                      "Fig. 9: ideal against sagging cables, " + what + "; ideal " + proven(ide)});
    row(table, name + where, sag);
    if (have_ideal) row(table, name + where + " ideal", ide);
  }
  return table.str() + notes.str();
}

}  // namespace catena::app
