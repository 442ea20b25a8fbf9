#include "output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include "command.hpp"

namespace catena::app {

namespace fs = std::filesystem;

namespace {

// The temporaries that exist now, for the signal handler: plain char arrays, since a handler
// may only call async-signal-safe functions (unlink, raise).
constexpr int kSlots = 16;
char slot_path[kSlots][4096];
volatile sig_atomic_t slot_used[kSlots];
std::mutex slot_mutex;

extern "C" void remove_temporaries(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (slot_used[i]) ::unlink(slot_path[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;  // nohup
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int take_slot(const fs::path& p) {
  const std::string s = p.string();
  if (s.size() >= sizeof slot_path[0]) return -1;  // too long to clean on a signal; still cleaned otherwise
  std::lock_guard<std::mutex> lock(slot_mutex);
  for (int i = 0; i < kSlots; ++i)
    if (!slot_used[i]) {
      std::memcpy(slot_path[i], s.c_str(), s.size() + 1);
      slot_used[i] = 1;
      return i;
    }
  return -1;
}

void free_slot(int& i) {
  if (i < 0) return;
  std::lock_guard<std::mutex> lock(slot_mutex);
  slot_used[i] = 0;
  i = -1;
}

[[noreturn]] void fail(const fs::path& p, const std::string& why) {
  throw InputError("cannot write " + p.string() + ": " + why);
}

// The file a path names once every symbolic link of its last component is followed.
fs::path follow_links(const fs::path& path) {
  fs::path t = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(t.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return t;
    if (hops == 40) fail(path, "too many levels of symbolic links");
    std::error_code ec;
    const fs::path link = fs::read_symlink(t, ec);
    if (ec) fail(path, ec.message());
    t = link.is_absolute() ? link : t.parent_path() / link;
  }
}

bool process_alive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno != ESRCH); }

// `.<stem>.tmp<pid><ext>` files of a target with this stem (the report and its .csv) left by
// processes that no longer run (killed before they could clean up) are removed.
void remove_stale_temporaries(const fs::path& dir, const std::string& stem) {
  const std::string prefix = "." + stem + ".tmp";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::size_t end_digits = name.find_first_not_of("0123456789", prefix.size());
    const std::string digits = name.substr(prefix.size(), end_digits - prefix.size());
    if (digits.empty() || digits.size() > 9 || (end_digits != std::string::npos && name[end_digits] != '.')) continue;
    const long pid = std::stol(digits);
    if (pid == long(::getpid()) || process_alive(pid)) continue;
    std::error_code rm;
    if (it->is_regular_file(rm)) fs::remove(it->path(), rm);
  }
}

}  // namespace

OutputFile::OutputFile(const fs::path& path) : path_(path) {
  if (path.empty() || path.filename().empty()) fail(path, "not a file name");
  target_ = follow_links(path);
  struct stat st {};
  const bool exists = ::lstat(target_.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) fail(path, std::strerror(errno));
  if (exists && S_ISDIR(st.st_mode)) fail(path, "is a directory");
  if (exists && !S_ISREG(st.st_mode)) fail(path, "not a regular file (catena writes regular files only)");
  const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  std::error_code ec;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) created_.push_back(d);
  fs::create_directories(dir, ec);
  if (ec) fail(path, "cannot create folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir, ec)) fail(path, dir.string() + " is not a folder");
  const std::string stem = target_.stem().string(), ext = target_.extension().string();
  remove_stale_temporaries(dir, stem);
  tmp_ = dir / ("." + stem + ".tmp" + std::to_string(::getpid()) + ext);
  install_handlers();
  slot_ = take_slot(tmp_);
  for (int attempt = 0; attempt < 2 && fd_ < 0; ++attempt) {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno == EEXIST && attempt == 0) ::unlink(tmp_.c_str());  // our pid's, from an earlier process
  }
  if (fd_ < 0) {
    const int e = errno;
    free_slot(slot_);
    for (const fs::path& d : created_) fs::remove(d, ec);
    fail(path, std::strerror(e));
  }
  if (exists) (void)::fchmod(fd_, st.st_mode & 07777);  // the replaced file's permissions
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    std::error_code ec;
    for (const fs::path& d : created_) fs::remove(d, ec);  // the folders it made, if still empty
  }
  tmp_.clear();
  free_slot(slot_);
}

void OutputFile::write(const std::string& content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd_, content.data() + done, content.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail(path_, std::strerror(w < 0 ? errno : EIO));
    done += std::size_t(w);
  }
}

void commit(const std::vector<std::pair<OutputFile*, std::optional<std::string>>>& outputs) {
  const auto discard_all = [&] {
    for (const auto& [f, c] : outputs) f->discard();
  };
  try {
    for (const auto& [f, content] : outputs) {
      if (f->fd_ < 0) fail(f->path_, "already written");
      if (content) f->write(*content);
      const int fd = f->fd_;
      f->fd_ = -1;
      if (::close(fd) != 0) fail(f->path_, std::strerror(errno));  // a full disk may show only here
    }
  } catch (...) {
    discard_all();
    throw;
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    OutputFile& f = *outputs[i].first;
    if (::rename(f.tmp_.c_str(), f.target_.c_str()) != 0) {
      const int e = errno;
      for (std::size_t k = 0; k < i; ++k) ::unlink(outputs[k].first->target_.c_str());
      discard_all();
      fail(f.path_, std::strerror(e));
    }
    f.tmp_.clear();
    f.created_.clear();
    free_slot(f.slot_);
  }
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  OutputFile f(path);
  commit({{&f, content}});
}

}  // namespace catena::app
