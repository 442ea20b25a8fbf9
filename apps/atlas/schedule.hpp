// Who runs which slice. Alone: `threads` workers take the next slice as they finish one. Under
// mpirun: rank 0 hands out slice indices one at a time, to whichever rank asks (its own worker
// thread included), so that slices ten times slower than others do not hold a rank idle. Every
// worker first looks for the slice's recorded outcome (slice.hpp) and runs only what is missing.
#pragma once

#include <filesystem>

#include "atlas/spec.hpp"

namespace catena::app::atlas {

struct Tally {
  int done = 0, skipped = 0, failed = 0, timeout = 0;
};

struct Run {
  std::filesystem::path exe, dir;
  const Spec* spec = nullptr;
  bool retry_failed = false;
};

// Alone, with `threads` workers.
Tally run_threads(const Run& run, int threads);

// One rank of an MPI job of `size` ranks (MPI initialised). Rank 0 returns the tally of every
// rank; the others return theirs.
Tally run_mpi(const Run& run, int rank, int size);

// MPI_Bcast of one int from `root`, waiting without spinning (while rank 0 writes the index).
void wait_for(int& value, int root);

}  // namespace catena::app::atlas
