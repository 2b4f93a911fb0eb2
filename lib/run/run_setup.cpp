// ridgedem/run/run_setup.cpp — see run_setup.hpp.
#include "run/run_setup.hpp"

#include <omp.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/result_file.hpp"

namespace ridgedem::run {
namespace fs = std::filesystem;

int apply_threads(std::int64_t requested, const std::string& key, std::vector<std::string>& warnings) {
  constexpr std::int64_t kMax = 4096;
  if (requested < 0 || requested > kMax)
    throw InputError(key, std::to_string(requested),
                     "the thread count must be 0 (all cores) or 1 … " + std::to_string(kMax));
  if (requested > 0) omp_set_num_threads(static_cast<int>(requested));
  const int threads = omp_get_max_threads();
  const int cores = omp_get_num_procs();
  if (threads > cores)
    warnings.push_back(std::to_string(threads) + " threads on " + std::to_string(cores) +
                       " cores: the run is valid (and bit-identical to any other with " + std::to_string(threads) +
                       " threads) but oversubscribed and much slower");
  return threads;
}

std::string check_result_path(const std::string& out, const std::string& key) {
  if (out.empty()) throw InputError(key, "(missing)", "a result path RESULT.h5 is required");
  const fs::path p = fs::absolute(out);
  if (fs::is_directory(p)) throw InputError(key, out, "is a directory; give a result file such as " + (p / "result.h5").string());
  if (!fs::is_directory(p.parent_path()))
    throw InputError(key, out, "the folder " + p.parent_path().string() + " does not exist");
  if (fs::exists(p) && !io::is_result_file(p.string()))
    throw InputError(key, out, "exists and is not a ridgedem result (refusing to overwrite it)");
  return p.string();
}

std::string check_checkpoint_path(const std::string& path, const std::string& result_path, const std::string& key) {
  const fs::path p = fs::absolute(path);
  if (fs::is_directory(p)) throw InputError(key, path, "is a directory; give a checkpoint file");
  if (p == fs::path(result_path)) throw InputError(key, path, "is the result path; the checkpoint needs its own file");
  if (!fs::is_directory(p.parent_path()))
    throw InputError(key, path, "the folder " + p.parent_path().string() + " does not exist");
  // Writable? Try it now rather than at the first checkpoint, hours into the run.
  const fs::path probe = p.parent_path() / (".ridgedem-write-test-" + std::to_string(::getpid()));
  {
    std::ofstream o(probe);
    if (!o) throw InputError(key, path, "the folder " + p.parent_path().string() + " is not writable");
  }
  std::error_code ec;
  fs::remove(probe, ec);
  return p.string();
}

std::string default_checkpoint_path(const std::string& result_path) {
  fs::path p(result_path);
  p.replace_extension(".checkpoint.h5");
  return p.string();
}

std::string unstable_checkpoint_path(const std::string& checkpoint_path) {
  fs::path p(checkpoint_path);
  p.replace_extension(".unstable.h5");
  return p.string();
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
};
}  // namespace

std::uint64_t scene_hash(const integrate::System& sys) {
  Fnv f;
  for (const auto& s : sys.shapes->body) {
    f.value(s.num_vertices());
    for (int i = 0; i < s.num_vertices(); ++i)
      for (int c = 0; c < 3; ++c) f.value(s.vertex(i)[c]);
    f.value(s.num_faces());
    for (int k = 0; k < s.num_faces(); ++k) {
      f.value(s.face_size(k));
      for (int j = 0; j < s.face_size(k); ++j) f.value(s.face_vertex(k, j));
    }
  }
  const ParticleState& st = sys.state;
  for (std::size_t i = 0; i < st.size(); ++i) {
    f.value(st.shape[i]);
    f.value(static_cast<std::uint8_t>(st.motion[i]));
    f.value(st.mass[i]);
    for (int c = 0; c < 3; ++c) f.value(st.inertia[i][c]);
  }
  return f.h;
}

}  // namespace ridgedem::run
