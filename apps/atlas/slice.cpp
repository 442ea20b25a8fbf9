#include "atlas/slice.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "catena/report/report.hpp"
#include "catena/robots/json_input.hpp"
#include "output.hpp"

namespace catena::app::atlas {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Child {
  int exit_code = -1;   // -1: killed by a signal, or not started
  int signal = 0;
  bool timed_out = false;
  std::string err;      // its stderr
  double seconds = 0.0;
};

// Runs `exe args...` with stdout discarded and stderr kept, killed after `limit` seconds (SIGTERM,
// so that it removes its temporaries; SIGKILL 2 s later). The child gets SIGTERM too when the
// thread that started it dies (PR_SET_PDEATHSIG): an atlas that is killed leaves no slice running.
Child run_child(const fs::path& exe, const std::vector<std::string>& args, double limit) {
  Child c;
  std::vector<std::string> words{exe.string(), "-q"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    c.err = "catena: error: cannot make a pipe";
    return c;
  }
  const pid_t parent = ::getpid();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(fds[1], 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    c.err = "catena: error: cannot start a child process";
    return c;
  }
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  bool open = true;
  double killed_at = -1.0;
  while (open) {
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, 100) > 0) {
      char buf[4096];
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n > 0 && c.err.size() < 65536) c.err.append(buf, std::size_t(n));
      if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) open = false;
    }
    const double t = elapsed();
    if (killed_at < 0.0 && t > limit) {
      c.timed_out = true;
      ::kill(pid, SIGTERM);
      killed_at = t;
    } else if (killed_at >= 0.0 && t > killed_at + 2.0) {
      ::kill(pid, SIGKILL);
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.seconds = elapsed();
  if (WIFEXITED(status)) c.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) c.signal = WTERMSIG(status);
  return c;
}

// The child's last line of error, without "catena: ", or what stopped it.
std::string reason(const Child& c, const std::string& stage) {
  std::string e = c.err;
  while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
  std::string last = e.substr(e.find_last_of('\n') == std::string::npos ? 0 : e.find_last_of('\n') + 1);
  if (last.rfind("catena: ", 0) == 0) last.erase(0, 8);
  if (last.size() > 400) last = last.substr(0, 400) + "...";
  if (c.signal) return stage + ": killed by signal " + std::to_string(c.signal) + (last.empty() ? "" : " (" + last + ")");
  if (last.empty()) return stage + ": exit code " + std::to_string(c.exit_code);
  return stage + ": " + io::printable(last);
}

json slice_json(const SliceJob& s) {
  return {{"index", s.index},
          {"robot", s.robot},
          {"robot_name", s.robot_name},
          {"z", s.z},
          {"T", s.T},
          {"L_max", s.has_L_max ? json(s.L_max) : json(nullptr)},
          {"h", s.has_h ? json(s.h) : json(nullptr)},
          {"cables", workspace::to_string(s.model)},
          {"rpy_deg", s.rpy_deg ? json(*s.rpy_deg) : json(nullptr)},
          {"certified", s.certified},
          {"start", {s.start_x, s.start_y}},
          {"step", s.step}};
}

bool readable_json(const fs::path& p) {
  try {
    io::parse_json(io::read_input_file(p, std::size_t(1) << 30));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The slice's files, and the temporaries `.<hash>.*` of a run killed while writing them: only
// this slice's worker writes files of that name.
void remove_outputs(const SlicePaths& p, const std::string& hash) {
  std::error_code ec;
  for (const fs::path& f : {p.report, p.csv, p.verify, p.outcome}) fs::remove(f, ec);
  const std::string prefix = "." + hash + ".";
  for (fs::directory_iterator it(p.outcome.parent_path(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0 && it->is_regular_file(ec)) fs::remove(it->path(), ec);
}

}  // namespace

SlicePaths slice_paths(const fs::path& dir, const SliceJob& s) {
  const fs::path d = dir / "slices" / s.hash.substr(0, 2);
  return {d / (s.hash + ".report.json"), d / (s.hash + ".report.csv"), d / (s.hash + ".verify.json"),
          d / (s.hash + ".slice.json")};
}

std::optional<Outcome> read_outcome(const fs::path& dir, const SliceJob& s) {
  try {
    const json o = io::parse_json(io::read_input_file(slice_paths(dir, s).outcome, std::size_t(1) << 20));
    const auto status = workspace::parse_name<SliceStatus>(o.at("status").get<std::string>());
    if (o.at("schema") != "catena-atlas-slice/1" || o.at("hash") != s.hash || !status) return std::nullopt;
    return Outcome{*status, o.at("reason").get<std::string>(), o.at("seconds").at("trace").get<double>(),
                   o.at("seconds").at("verify").get<double>()};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<Outcome> recorded(const fs::path& dir, const SliceJob& s, const Spec& spec, bool retry_failed) {
  const std::optional<Outcome> o = read_outcome(dir, s);
  if (!o || o->status == SliceStatus::timeout || (o->status == SliceStatus::failed && retry_failed)) return std::nullopt;
  if (o->status == SliceStatus::failed) return o;
  const SlicePaths p = slice_paths(dir, s);
  try {
    workspace::report_from_json_text(io::read_input_file(p.report, std::size_t(1) << 30));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!fs::is_regular_file(p.csv)) return std::nullopt;
  if (spec.verify && s.certified && !readable_json(p.verify)) return std::nullopt;
  return o;
}

Outcome run_slice(const fs::path& exe, const fs::path& dir, const SliceJob& s, const Spec& spec) {
  const SlicePaths p = slice_paths(dir, s);
  remove_outputs(p, s.hash);  // what an earlier, unfinished run left
  fs::create_directories(p.outcome.parent_path());
  Outcome out;
  std::vector<std::string> trace = trace_args(s);
  trace.insert(trace.end(), {"-o", p.report.string()});
  const Child t = run_child(exe, trace, spec.timeout);
  out.trace_s = t.seconds;
  if (t.timed_out) {
    out.status = SliceStatus::timeout;
    out.reason = "trace: no result within the SPEC's timeout";
  } else if (t.exit_code != 0) {
    out.reason = reason(t, "trace");
  } else if (spec.verify && s.certified) {
    const Child v = run_child(exe,
                              {"verify", p.report.string(), "--robot", s.robot_file.string(), "--threads", "1",
                               "--allow-uncertain", "-o", p.verify.string()},
                              spec.timeout - t.seconds);
    out.verify_s = v.seconds;
    if (v.timed_out) {
      out.status = SliceStatus::timeout;
      out.reason = "verify: no result within the SPEC's timeout";
    } else if (v.exit_code != 0) {
      out.reason = reason(v, "verify");
    } else {
      out.status = SliceStatus::done;
    }
  } else {
    out.status = SliceStatus::done;
  }
  if (out.status != SliceStatus::done) remove_outputs(p, s.hash);
  const json o{{"schema", "catena-atlas-slice/1"},
               {"hash", s.hash},
               {"slice", slice_json(s)},
               {"status", workspace::to_string(out.status)},
               {"reason", out.reason},
               {"seconds", {{"trace", out.trace_s}, {"verify", out.verify_s}}}};
  write_file_atomically(p.outcome, o.dump(1) + "\n");
  return out;
}

}  // namespace catena::app::atlas
