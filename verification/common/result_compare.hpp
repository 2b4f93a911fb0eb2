// verification/common/result_compare.hpp — bit-for-bit comparison of two result files: every dataset below
// /series, /snapshots and /shapes (and any further groups asked for), read as float64. For the resume rungs.
#pragma once
#include <catch2/catch.hpp>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "io/result_layout.hpp"

namespace ridgedem::verify {

/// Every dataset below `group` (recursively) as name -> doubles.
inline void collect_datasets(hid_t file, const std::string& group, std::map<std::string, std::vector<double>>& out) {
  namespace h5 = ridgedem::io::h5;
  for (const auto& name : h5::list(file, group)) {
    const std::string p = group + "/" + name;
    H5O_info_t info;
    H5Oget_info_by_name(file, p.c_str(), &info, H5P_DEFAULT);
    if (info.type == H5O_TYPE_GROUP) collect_datasets(file, p, out);
    else out[p] = h5::read_dataset<double>(file, p);
  }
}

inline std::map<std::string, std::vector<double>> result_datasets(const std::string& path,
                                                                  const std::vector<std::string>& extra = {}) {
  namespace h5 = ridgedem::io::h5;
  h5::Id f = h5::open_file(path);
  std::map<std::string, std::vector<double>> out;
  for (const char* g : {io::layout::kSeries, io::layout::kSnapshots, io::layout::kShapes}) collect_datasets(f, g, out);
  for (const std::string& g : extra)
    if (h5::exists(f, g)) collect_datasets(f, g, out);
  return out;
}

/// Requires the same datasets with identical values (the same bits in every double: restarts must be exact).
inline void require_identical_results(const std::string& a, const std::string& b,
                                      const std::vector<std::string>& extra = {}) {
  const auto da = result_datasets(a, extra), db = result_datasets(b, extra);
  REQUIRE(da.size() == db.size());
  for (const auto& [name, va] : da) {
    INFO(name);
    REQUIRE(db.count(name));
    const auto& vb = db.at(name);
    REQUIRE(va.size() == vb.size());
    std::size_t mismatches = 0;
    // bit patterns, so that NaN (an empty profile bin) equals the same NaN
    for (std::size_t i = 0; i < va.size(); ++i) mismatches += std::memcmp(&va[i], &vb[i], sizeof(double)) != 0;
    CHECK(mismatches == 0);
  }
}

}  // namespace ridgedem::verify
