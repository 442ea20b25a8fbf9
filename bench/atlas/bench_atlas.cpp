// Slices per second of `catena atlas` on 8 MARIONET-CRANE slices (z = 1.5 to 2.9 m, T = 505 N,
// certified and verified), alone with 1 and 2 threads and under mpirun with 1 and 2 ranks, each
// into a fresh folder. Ratios against alone with 1 thread, run in the same process.
// CATENA_BENCH_SLICES=k: k slices instead of 8.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

int main() {
  namespace fs = std::filesystem;
  const int n = std::getenv("CATENA_BENCH_SLICES") ? std::max(1, std::atoi(std::getenv("CATENA_BENCH_SLICES"))) : 8;
  const fs::path dir = fs::temp_directory_path() / ("catena-bench-atlas-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.json";
  std::ofstream(spec) << R"({"robots": "marionet-crane", "T": 505, "z": {"from": 1.5, "step": 0.2, "to": )"
                      << 1.5 + 0.2 * (n - 1) + 0.01 << "}}";
  const std::string catena = CATENA_BINARY_DIR "/apps/catena -q atlas " + spec.string();
  const std::string mpirun = CATENA_MPIEXEC " --allow-run-as-root --oversubscribe -n ";
  struct Config {
    std::string name, launcher, options;
  };
  const std::vector<Config> configs{{"alone, 1 thread", "", "--threads 1"},
                                    {"alone, 2 threads", "", "--threads 2"},
                                    {"mpirun -n 1", mpirun + "1 ", ""},
                                    {"mpirun -n 2", mpirun + "2 ", ""}};
  std::printf("%d slices\n%-20s%10s%12s%8s\n", n, "run", "time [s]", "slices/s", "ratio");
  double base = 0.0, one_rank = 0.0;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const fs::path out = dir / ("out" + std::to_string(k));
    const std::string cmd = configs[k].launcher + catena + " -o " + out.string() + " " + configs[k].options;
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(cmd.c_str());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rc != 0) std::printf("(%s: exit status %d)\n", configs[k].name.c_str(), rc);
    const double rate = n / s;
    if (k == 0) base = rate;
    if (k == 2) one_rank = rate;
    std::printf("%-20s%10.2f%12.3f%8.2f\n", configs[k].name.c_str(), s, rate, rate / base);
    if (k == 3) std::printf("mpirun -n 2 against mpirun -n 1: %.2f\n", rate / one_rank);
  }
  fs::remove_all(dir);
  return 0;
}
