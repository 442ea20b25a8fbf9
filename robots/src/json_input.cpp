#include "catena/robots/json_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unordered_set>
#include <vector>

namespace catena::io {

std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked on the open file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputFileError(path.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  std::string text;
  std::string problem;
  if (::fstat(fd, &st) != 0)
    problem = std::string("cannot read: ") + std::strerror(errno);
  else if (S_ISDIR(st.st_mode))
    problem = "is a directory, not a file";
  else if (!S_ISREG(st.st_mode))
    problem = "is not a regular file";
  else if (std::size_t(st.st_size) > max_bytes)
    problem = "is larger than " + std::to_string(max_bytes >> 20) + " MiB";
  if (problem.empty()) {
    text.resize(std::size_t(st.st_size));
    std::size_t got = 0;
    while (got < text.size()) {
      const ssize_t r = ::read(fd, text.data() + got, text.size() - got);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        problem = r < 0 ? std::string("cannot read: ") + std::strerror(errno) : "changed while being read";
        break;
      }
      got += std::size_t(r);
    }
  }
  ::close(fd);
  if (!problem.empty()) throw InputFileError(path.string() + ": " + problem);
  return text;
}

std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

nlohmann::json parse_json(std::string_view text, int max_depth) {
  using json = nlohmann::json;
  // The objects and arrays being read, innermost last (the callback sees them open and close in
  // document order), with the keys each object has had so far.
  struct Open {
    bool object = false;
    std::string name;  // the key it stands under, "[]" inside an array
    std::unordered_set<std::string> keys;
    std::string key;   // the object's last key
  };
  std::vector<Open> open;
  const auto where = [&] {
    std::string w;
    for (const Open& o : open)
      if (o.name == "[]") w += o.name;
      else if (!o.name.empty()) w += (w.empty() ? "" : ".") + o.name;
    return w.empty() ? std::string("the top level") : "'" + printable(w) + "'";
  };
  json::parser_callback_t check = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= max_depth)
          throw InputFileError("JSON nested deeper than " + std::to_string(max_depth) + " levels at " + where());
        open.push_back({event == json::parse_event_t::object_start,
                        open.empty() ? std::string() : open.back().object ? open.back().key : "[]", {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        open.pop_back();
        break;
      case json::parse_event_t::key: {
        std::string k = parsed.get<std::string>();
        if (!open.back().keys.insert(k).second)
          throw InputFileError("JSON key '" + printable(k) + "' given twice in the object at " + where());
        open.back().key = std::move(k);
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), check);
  } catch (const json::exception& e) {  // syntax errors, and numbers that overflow (1e999)
    throw InputFileError("not valid JSON: " + printable(e.what()));
  }
}

}  // namespace catena::io
