// catena atlas SPEC.json -o DIR: many slices (docs/atlas.md), alone on threads or under mpirun,
// each traced and verified in a child process, named by the hash of its inputs so that a rerun
// does only what is missing. Exit 0 when every slice is done, 1 when some failed or timed out,
// 2 for bad input.
#include <mpi.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <thread>

#include "atlas/index.hpp"
#include "atlas/schedule.hpp"
#include "atlas/spec.hpp"
#include "command.hpp"
#include "output.hpp"

namespace {

namespace fs = std::filesystem;
using catena::app::InputError;
namespace atlas = catena::app::atlas;

struct AtlasArgs {
  std::string spec, dir;
  int threads = 0;
  bool retry_failed = false;
};

// mpirun (Open MPI), srun and other PMI launchers say so in the environment.
bool under_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

// DIR refused before anything is made, by every rank alike: not a folder, or not writable.
void check_dir(const fs::path& dir) {
  fs::path d = dir;
  struct stat st {};
  while (::stat(d.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) throw InputError("-o " + dir.string() + ": " + std::strerror(errno));
    const fs::path up = d.has_parent_path() && d.parent_path() != d ? d.parent_path() : fs::path(".");
    if (up == d) break;
    d = up;
  }
  if (!S_ISDIR(st.st_mode))
    throw InputError("-o " + dir.string() + ": " + (d == dir ? "not a folder" : d.string() + " is not a folder"));
  if (::access(d.c_str(), W_OK | X_OK) != 0) throw InputError("-o " + dir.string() + ": " + d.string() + " is not writable");
}

fs::path self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find this program's file (/proc/self/exe): " + ec.message());
  return p;
}

int finish(const fs::path& dir, const atlas::Spec& spec, catena::app::OutputFile& json, catena::app::OutputFile& csv,
           const atlas::Tally& t) {
  const atlas::Index index = atlas::build_index(dir, spec);
  for (const auto& [name, content] : index.ply) catena::app::write_file_atomically(dir / "stacks" / name, content);
  catena::app::commit({{&json, index.json}, {&csv, index.csv}});
  catena::app::progress("atlas", std::to_string(t.done) + " done, " + std::to_string(t.skipped) + " skipped (done before), " +
                                     std::to_string(t.failed) + " failed, " + std::to_string(t.timeout) +
                                     " timed out -> " + json.path().string());
  return index.all_done ? 0 : 1;
}

int run_atlas(const AtlasArgs& a) {
  const atlas::Spec spec = atlas::read_spec(a.spec);
  const fs::path dir(a.dir);
  check_dir(dir);
  if (a.threads < 0 || a.threads > 256) throw InputError("--threads must lie in 0..256");
  const bool mpi = under_mpi();
  if (mpi && a.threads > 1) throw InputError("--threads: under mpirun each rank runs one slice at a time; start more ranks");
  const atlas::Run run{self_exe(), dir, &spec, a.retry_failed};
  if (!mpi) {
    catena::app::OutputFile json(dir / "index.json"), csv(dir / "index.csv");
    const int threads = a.threads > 0 ? a.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    catena::app::progress("atlas", std::to_string(spec.slices.size()) + " slices, " + std::to_string(threads) + " at a time");
    return finish(dir, spec, json, csv, atlas::run_threads(run, threads));
  }
  int provided = 0, rank = 0, size = 1;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int code = 0;
  try {
    std::optional<catena::app::OutputFile> json, csv;
    if (rank == 0) {
      json.emplace(dir / "index.json");
      csv.emplace(dir / "index.csv");
      catena::app::progress("atlas", std::to_string(spec.slices.size()) + " slices, " + std::to_string(size) + " MPI ranks");
    }
    const atlas::Tally t = size > 1 ? atlas::run_mpi(run, rank, size) : atlas::run_threads(run, 1);
    if (rank == 0) code = finish(dir, spec, *json, *csv, t);
  } catch (const InputError& e) {
    std::cerr << "catena: error: " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  atlas::wait_for(code, 0);  // every rank exits with rank 0's code
  MPI_Finalize();
  return code;
}

const bool registered = catena::app::register_command(
    {"atlas", "many slices from a SPEC (robots, z, T, L_max, h, cables): alone or under mpirun, resumable",
     [](catena::app::Options& sub) -> std::function<int()> {
       auto a = std::make_shared<AtlasArgs>();
       sub.option("spec", a->spec, "SPEC.json (docs/atlas.md)").required();
       sub.option("-o,--output", a->dir, "folder of the atlas").required();
       sub.option("--threads", a->threads, "slices at a time when alone (0: every core)").show_default();
       sub.flag("--retry-failed", a->retry_failed, "run again the slices an earlier run recorded as failed");
       return [a] { return run_atlas(*a); };
     }});

}  // namespace
