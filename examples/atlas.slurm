#!/bin/bash
# catena atlas on a Slurm cluster: sbatch examples/atlas.slurm SPEC.json DIR
# One slice at a time per task; DIR must lie on a file system every node sees. Submitting the same
# job again resumes: the slices already done are skipped.
#SBATCH --job-name=catena-atlas
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=catena-atlas-%j.log
set -euo pipefail
spec=${1:?usage: sbatch examples/atlas.slurm SPEC.json DIR}
dir=${2:?usage: sbatch examples/atlas.slurm SPEC.json DIR}
catena=${CATENA:-build/release/apps/catena}
# Open MPI reads the allocation from Slurm; `srun --mpi=pmix "$catena" atlas ...` works as well
# where Slurm was built with PMIx.
mpirun "$catena" -q atlas "$spec" -o "$dir"
