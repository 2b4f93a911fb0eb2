// ridgedem/run/run_setup.hpp — the checks a run makes before it starts, each with one rule: the thread count,
// the output and checkpoint paths, and the identity of a scene rebuilt for a resume.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "integrate/system.hpp"

namespace ridgedem::run {

/// One rule for `--threads N` and `run.threads = N`: 0 = all cores (OpenMP's default, or OMP_NUM_THREADS),
/// 1 … 4096 = that many. Outside: InputError naming `key`. Above the machine's core count: a warning (the run is
/// valid but oversubscribed). Applies the count to OpenMP and returns the threads the run will use.
int apply_threads(std::int64_t requested, const std::string& key, std::vector<std::string>& warnings);

/// Refuses, before anything runs, a result path that is missing, names a directory, lies in a missing folder,
/// or names an existing file that is not a ridgedem result (e.g. the case file itself). Returns it absolute.
std::string check_result_path(const std::string& out, const std::string& key = "--out");
/// Refuses a checkpoint path whose folder is missing or not writable (tried by creating a file there), that
/// names a directory, or that equals the result path. Returns it absolute.
std::string check_checkpoint_path(const std::string& path, const std::string& result_path, const std::string& key);

/// "<dir>/<stem>.checkpoint.h5" beside a result "<dir>/<stem>.h5".
std::string default_checkpoint_path(const std::string& result_path);
/// Where the last good state of a run that went unstable is written: "<checkpoint stem>.unstable.h5", so that
/// the last regular checkpoint is kept.
std::string unstable_checkpoint_path(const std::string& checkpoint_path);

/// FNV-1a hash of what a resume rebuilds from the case: shape table (vertices and faces), and per particle the
/// shape index, motion, mass and inertia.
std::uint64_t scene_hash(const integrate::System& sys);

}  // namespace ridgedem::run
