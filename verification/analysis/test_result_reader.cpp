// Rung `analysis` — io/result_reader: result files into plain records, bad files refused with clear messages.
//
// Claim: an HDF5 file written here with the HDF5 C API following io/result_layout.hpp (version kLayoutVersion:
// /meta attributes, /series/delta and /series/F with units, /profiles/0, /failures) is read back bit-for-bit
// (values are stored as float64, so no tolerance); a file of another layout version, a file without the F series,
// a non-result file and a CSV record without a delta column are refused with a message naming the file and
// the reason. The CSV force record (header "# ridgedem force record csv 1") is read with its meta. A file written by
// io::write_result itself (fixed-length UTF-8 string attributes, int64 version) is read back too.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "io/result_layout.hpp"
#include "io/result_reader.hpp"
#include "io/result_file.hpp"

using namespace ridgedem::io;

namespace {
void attr_d(hid_t o, const char* n, double v) {
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(o, n, H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Sclose(s);
}
void attr_i(hid_t o, const char* n, long long v) {
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(o, n, H5T_NATIVE_LLONG, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_LLONG, &v);
  H5Aclose(a);
  H5Sclose(s);
}
void attr_s(hid_t o, const char* n, const std::string& v) {
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  hid_t a = H5Acreate2(o, n, t, s, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = v.c_str();
  H5Awrite(a, t, &p);
  H5Aclose(a);
  H5Tclose(t);
  H5Sclose(s);
}
hid_t dset(hid_t g, const char* n, const std::vector<double>& v, hsize_t rows = 0) {
  hsize_t dims[2] = {rows ? rows : v.size(), rows ? v.size() / rows : 1};
  hid_t s = H5Screate_simple(rows ? 2 : 1, dims, nullptr);
  hid_t d = H5Dcreate2(g, n, H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  return d;
}
void write_file(const std::string& path, int version, bool with_F) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t m = H5Gcreate2(f, "/meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attr_i(m, "layout_version", version);
  attr_s(m, "commit", "abc123def456");
  attr_s(m, "set", "S4");
  attr_i(m, "seed", 42);
  attr_d(m, "lambda", 1.0);
  attr_d(m, ridgedem::io::layout::kAttrH, 0.048);
  attr_d(m, ridgedem::io::layout::kAttrRidgeLength, 6.0);
  H5Gclose(m);
  hid_t s = H5Gcreate2(f, "/series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<double> t{0, 1, 2, 3}, d{0, 0.05, 0.1, 0.15}, F{0, 1.5, 2.25, 1.0 / 3.0};
  hid_t a = dset(s, "time", t); attr_s(a, "unit", "s"); H5Dclose(a);
  a = dset(s, "delta", d); attr_s(a, "unit", "m"); H5Dclose(a);
  if (with_F) { a = dset(s, "F", F); attr_s(a, "unit", "N"); H5Dclose(a); }
  H5Gclose(s);
  hid_t p = H5Gcreate2(f, "/profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t p0 = H5Gcreate2(p, "0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attr_d(p0, "delta", 0.15);
  H5Dclose(dset(p0, "x", {0, 1, 2}));
  H5Dclose(dset(p0, "top", {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, 2));
  H5Dclose(dset(p0, "bottom", {-1, -2, -3, -4, -5, -6}, 2));
  H5Gclose(p0);
  H5Gclose(p);
  hid_t fl = H5Gcreate2(f, "/failures", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const char* n : {"delta", "x", "y", "z", "mode"}) H5Dclose(dset(fl, n, {0.1, 0.12}));
  H5Gclose(fl);
  H5Fclose(f);
}
}  // namespace

TEST_CASE("an HDF5 result of the current layout is read back exactly", "[analysis][reader]") {
  const std::string path = "reader_ok.h5";
  write_file(path, ridgedem::io::layout::kLayoutVersion, true);
  const auto r = read_result(path);
  CHECK(r.meta.format == "hdf5");
  CHECK(r.meta.set == "S4");
  CHECK(r.meta.seed == 42);
  CHECK(r.meta.commit == "abc123def456");
  CHECK(r.meta.h == 0.048);
  CHECK(r.meta.ridge_length == 6.0);
  REQUIRE(r.series.count("F"));
  CHECK(r.series.at("F").values[3] == 1.0 / 3.0);
  CHECK(r.series.at("F").unit == "N");
  CHECK(r.series.at("delta").unit == "m");
  REQUIRE(r.profiles.size() == 1);
  CHECK(r.profiles[0].bottom.size() == 2);
  CHECK(r.profiles[0].bottom[1][2] == -6);
  CHECK(r.profiles[0].top[0][1] == 0.2);
  CHECK(r.has_failures);
  CHECK(r.failures.y[1] == 0.12);
  std::remove(path.c_str());
}

TEST_CASE("another layout version, a missing series, a foreign file are refused", "[analysis][reader]") {
  write_file("reader_v99.h5", 99, true);
  CHECK_THROWS_WITH(read_result("reader_v99.h5"),
                    Catch::Contains("reader_v99.h5") && Catch::Contains("layout version 99") &&
                        Catch::Contains("reads version " + std::to_string(ridgedem::io::layout::kLayoutVersion)));
  write_file("reader_noF.h5", ridgedem::io::layout::kLayoutVersion, false);
  CHECK_THROWS_WITH(read_result("reader_noF.h5"), Catch::Contains("missing series 'F'"));
  { std::ofstream o("reader_foreign.txt"); o << "hello,world\n1,2\n"; }
  CHECK_THROWS_WITH(read_result("reader_foreign.txt"), Catch::Contains("not a ridgedem result"));
  CHECK_THROWS_WITH(read_result("does_not_exist.h5"), Catch::Contains("cannot open file"));
  for (const char* p : {"reader_v99.h5", "reader_noF.h5", "reader_foreign.txt"}) std::remove(p);
}

TEST_CASE("CSV force records", "[analysis][reader]") {
  {
    std::ofstream o("reader_ok.csv");
    o << "# ridgedem force record csv 1\n# set = S1\n# seed = 3\n# commit = synthetic\n# lambda = 1\n"
         "# h = 0.095\n# ridge_length = 6\n# synthetic = true\ndelta [m],F [N]\n0,0\n0.5,12.5\n1,25\n";
  }
  const auto r = read_result("reader_ok.csv");
  CHECK(r.meta.format == "csv");
  CHECK(r.meta.set == "S1");
  CHECK(r.meta.seed == 3);
  CHECK(r.meta.h == 0.095);
  CHECK(r.meta.synthetic);
  CHECK(r.series.at("F").values[1] == 12.5);
  CHECK(r.series.at("F").unit == "N");
  {
    std::ofstream o("reader_nodelta.csv");
    o << "# ridgedem force record csv 1\ntime [s],F [N]\n0,0\n1,2\n";
  }
  CHECK_THROWS_WITH(read_result("reader_nodelta.csv"), Catch::Contains("missing series 'delta'"));
  {
    std::ofstream o("reader_v2.csv");
    o << "# ridgedem force record csv 2\ndelta [m],F [N]\n0,0\n";
  }
  CHECK_THROWS_WITH(read_result("reader_v2.csv"), Catch::Contains("csv version 2"));
  {
    std::ofstream o("reader_bad.csv");
    o << "# ridgedem force record csv 1\ndelta [m],F [N]\n0,0\n1,abc\n";
  }
  CHECK_THROWS_WITH(read_result("reader_bad.csv"), Catch::Contains("line 4") && Catch::Contains("abc"));
  for (const char* p : {"reader_ok.csv", "reader_nodelta.csv", "reader_v2.csv", "reader_bad.csv"}) std::remove(p);
}

TEST_CASE("a file written by io::write_result is read back", "[analysis][reader]") {
  using namespace ridgedem;
  const std::string path = "reader_writer.h5";
  std::vector<geometry::ConvexPolyhedron> shapes{geometry::ConvexPolyhedron::box(Vec3(0.5, 0.5, 0.1))};
  {
    io::RunRecord rec;
    rec.series = {{"time", "s", {}}, {"delta", "m", {}}, {"F", "N", {}}};
    for (int i = 0; i < 5; ++i) {
      rec.series[0].values.push_back(0.1 * i);
      rec.series[1].values.push_back(0.005 * i);
      rec.series[2].values.push_back(10.0 * i + 0.25);
    }
    io::GroupData g;
    g.path = "/profiles/0";
    g.attrs = {{"delta", 0.02}};
    g.datasets = {{"x", {0, 1, 2}, {}, "m"}, {"top", {1, 2, 3, 4, 5, 6}, {2, 3}, "m"},
                  {"bottom", {-1, -2, -3, -4, -5, -6}, {2, 3}, "m"}};
    rec.put_group(g);
    io::RunMeta m;
    m.set = "S1";
    m.seed = 99;
    m.lambda = 1;
    m.case_name = "reader_test";
    const std::vector<std::int32_t> shape_of_body{0};
    io::write_result(path, {&shapes, &shape_of_body, false, false, 7}, rec, m, 1.0, 5, 2e-5);
  }
  const auto r = read_result(path);
  CHECK(r.meta.layout_version == ridgedem::io::layout::kLayoutVersion);
  CHECK(r.meta.set == "S1");
  CHECK(r.meta.seed == 99);
  CHECK(r.meta.case_name == "reader_test");
  CHECK_FALSE(r.meta.commit.empty());
  CHECK(r.series.at("F").values[4] == 40.25);
  CHECK(r.series.at("delta").unit == "m");
  REQUIRE(r.profiles.size() == 1);
  CHECK(r.profiles[0].delta == 0.02);
  CHECK(r.profiles[0].bottom[1][2] == -6);
  std::remove(path.c_str());
  std::remove((path + ".xdmf").c_str());
}
