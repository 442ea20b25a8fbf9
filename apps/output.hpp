// The files a command writes. An OutputFile is opened before the work starts, so that a target
// that cannot be written is refused at once, not after minutes of tracing, and written at the end
// through its temporary file and a rename, so that no half-written file is ever seen.
//
// Only regular files are written: a target that is a directory, a device (/dev/null, /dev/full,
// /dev/stdout) or anything else but a regular file is refused. A symbolic link is followed and the
// file it names is replaced; the link stays. The temporary is `.<name>.tmp<pid>` beside the target:
// it is removed when the command fails or is interrupted (SIGINT, SIGTERM, SIGHUP), and one left by
// a process that died without cleaning up (SIGKILL) is removed by the next run writing that file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace catena::app {

class OutputFile {
 public:
  // Checks the target and creates the temporary; throws InputError.
  explicit OutputFile(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& path() const { return path_; }     // as given
  const std::filesystem::path& target() const { return target_; }  // symbolic links followed
  // `.<stem>.tmp<pid><extension>`: the target's extension kept, for a program that writes it
  // by name and picks the format from the extension (matplotlib).
  const std::filesystem::path& temporary() const { return tmp_; }

 private:
  friend void commit(const std::vector<std::pair<OutputFile*, std::optional<std::string>>>& outputs);
  void write(const std::string& content);
  void discard();

  std::filesystem::path path_, target_, tmp_;
  std::vector<std::filesystem::path> created_;  // folders made for it, deepest first
  int fd_ = -1;
  int slot_ = -1;  // in the signal handler's table of temporaries
};

// Writes every file's content to its temporary (nullopt: another program has written it), then
// renames them all into place: when any of them cannot be written, none is left (those already
// renamed are removed again). Throws InputError.
void commit(const std::vector<std::pair<OutputFile*, std::optional<std::string>>>& outputs);

// One file, checked and written at once (for outputs whose content is ready before they are named).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace catena::app
