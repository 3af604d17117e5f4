#include "photogonio/fit/study_shard.h"

#include <cstdlib>
#include <utility>

#include "photogonio/core/error.h"

namespace photogonio::fit {

namespace {

// A whole non-negative decimal integer below 2^31, or -1.
long parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(s);
}

Shard from_environment(const std::string& field) {
  static const std::pair<const char*, const char*> launchers[] = {
      {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
      {"PMI_RANK", "PMI_SIZE"},
      {"SLURM_PROCID", "SLURM_NTASKS"}};
  for (const auto& [rank_name, size_name] : launchers) {
    const char* rank = std::getenv(rank_name);
    const char* size = std::getenv(size_name);
    if (rank == nullptr || size == nullptr) continue;
    const long r = parse_count(rank), n = parse_count(size);
    if (r < 0 || n < 1 || r >= n)
      throw InputError("", 0, field,
                       std::string("auto: the environment's ") + rank_name + "=" + rank + " and " +
                           size_name + "=" + size + " are not a rank below a size");
    return {static_cast<int>(r + 1), static_cast<int>(n)};
  }
  throw InputError("", 0, field,
                   "auto: no rank in the environment (OMPI_COMM_WORLD_RANK/SIZE, PMI_RANK/SIZE or "
                   "SLURM_PROCID/NTASKS); run under mpirun or srun, or give K/N");
}

}  // namespace

Shard parse_shard(const std::string& text, const std::string& field) {
  if (text == "auto") return from_environment(field);
  const auto slash = text.find('/');
  const long k = slash == std::string::npos ? -1 : parse_count(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : parse_count(text.substr(slash + 1));
  if (k < 1 || n < 1 || k > n)
    throw InputError("", 0, field, "'" + text + "' is not K/N with 1 <= K <= N (e.g. 2/8), nor auto");
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::string shard_directory_name(const Shard& shard) {
  return "shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
}

bool in_shard(std::size_t job_index, const Shard& shard) {
  return static_cast<int>(job_index % static_cast<std::size_t>(shard.count)) == shard.index - 1;
}

}  // namespace photogonio::fit
