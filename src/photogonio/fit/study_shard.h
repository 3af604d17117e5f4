#pragma once
// A study split over processes or machines: shard K of N runs every job whose index in the
// study's job list is ≡ K − 1 (mod N) (round robin, so every shard gets subsets of every size),
// into DIR/shard-K-of-N/; the last shard to finish merges every shard's results into DIR, in
// the order of the job list, as a single process would have written them (fit/study.h).
#include <cstddef>
#include <string>

namespace photogonio::fit {

struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
};

// "K/N" (1 ≤ K ≤ N), or "auto": the rank and size an MPI launcher or Slurm gives each process
// (Open MPI's OMPI_COMM_WORLD_RANK/SIZE, MPICH's PMI_RANK/SIZE, Slurm's SLURM_PROCID/NTASKS).
// Bad text is an InputError naming `field`.
Shard parse_shard(const std::string& text, const std::string& field);

// "shard-K-of-N".
std::string shard_directory_name(const Shard& shard);

// Whether the job at `job_index` (0-based) of the study's job list belongs to `shard`.
bool in_shard(std::size_t job_index, const Shard& shard);

}  // namespace photogonio::fit
