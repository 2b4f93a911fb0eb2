// Rung `geometry` — import of convex polyhedra from a multi-object Wavefront OBJ, with noise repair.
//
// Claims and references:
//  1. The benchmark files (bench/data/voronoi-box-{512,2048}.obj, bench/data/README.md) import completely:
//     512 / 2048 bodies, each a valid ConvexPolyhedron. Their cells tile the box [0,8a]³ / [0,16a]²×[0,8a]
//     (a = 0.15 m) and each is scaled by s = 1.003 about its vertex mean, so Σ V = s³ V_box exactly (a similarity
//     scales volume by s³). Tolerance: the file rounds coordinates to 1e-9 m (|δ| ≤ 5e-10 m per coordinate, so a
//     vertex moves ≤ √3·5e-10 m); to first order a face plane then moves by at most that much, so each cell's
//     volume is within √3·5e-10·S_i (S_i its surface area). We assert |Σ V − s³ V_box| ≤ Σ √3·5e-10·S_i — about
//     3e-8 relative; a lost face, a wrong plane or a double-counted cell is ≥ 1e-4 off. Sharper, statistical:
//     the roundings are independent and zero-mean (cells carry their own vertex copies), a face plane fitted
//     through its m vertices has offset variance δ²/(3m), so Σ V has σ² = Σ_faces A_f² δ²/(3 m_f) (≈ 1e-10
//     relative); we assert 5σ. This catches a biased plane fit (e.g. through the outward-biased hull of the noisy
//     vertices, ≈ 36σ) that the worst-case bound would let through.
//  2. A noisy copy (every vertex jittered by up to ε = 2e-7 m per coordinate, every use of a vertex in a face a
//     separate jittered duplicate, every face with ≥ 4 vertices split along a diagonal) is repaired to the same
//     bodies: same count, each volume within 3·√3·ε·S_i of the clean one (first-order plane shift bound √3·ε·S_i,
//     ×3 for the plane fit over few points), and vertex and face counts as for the clean file.
//  3. What cannot be repaired is refused with a GeometryError naming the object (name and `o` line) and the
//     defect: open surface, non-convex (L-shaped prism, dented cube), missing vertex index, over capacity (a
//     40-gon prism), zero volume; and
//     OBJ syntax variants (v/vt/vn, negative indices, global indices across objects) parse to the same cube.
//  4. Import is deterministic: importing the same file again in the same process gives every body bit for bit
//     (vertices, face loops, normals, offsets). CGAL's hull returns its triangles in a varying order (and a
//     varying triangulation of coplanar points), which before the canonical plane order of obj_import.cpp made
//     some cells of voronoi-box-512 differ by 1e-15–1e-12 between calls — and same-seed runs of a scene differ.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/obj_import.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {
const std::string kBench = std::string(RIDGEDEM_DATA_DIR) + "/";

double surface_area(const ConvexPolyhedron& p) {
  double s = 0.0;
  for (int f = 0; f < p.num_faces(); ++f) {
    Vec3 a = Vec3::Zero();
    for (int k = 0; k < p.face_size(f); ++k)
      a += p.vertex(p.face_vertex(f, k)).cross(p.vertex(p.face_vertex(f, (k + 1) % p.face_size(f))));
    s += 0.5 * a.norm();
  }
  return s;
}

void check_box_sum(const std::vector<ImportedBody>& bodies, double box_volume) {
  constexpr double kRounding = 5e-10;  // half the last digit the file writes [m]
  double sum = 0.0, bound = 0.0, var = 0.0;
  for (const auto& b : bodies) {
    sum += b.volume;
    bound += std::sqrt(3.0) * kRounding * surface_area(b.shape);
    const auto& p = b.shape;
    for (int f = 0; f < p.num_faces(); ++f) {  // plane offset = mean of m independent roundings, var δ²/(3m)
      Vec3 a = Vec3::Zero();
      for (int k = 0; k < p.face_size(f); ++k)
        a += p.vertex(p.face_vertex(f, k)).cross(p.vertex(p.face_vertex(f, (k + 1) % p.face_size(f))));
      var += 0.25 * a.squaredNorm() * kRounding * kRounding / (3.0 * p.face_size(f));
    }
    REQUIRE(b.volume > 0.0);
    REQUIRE(std::abs(volume(b.shape) - b.volume) <= 1e-14 * b.volume);
  }
  const double expect = std::pow(1.003, 3) * box_volume;
  INFO("sum " << sum << " expected " << expect << " bound " << bound << " sigma " << std::sqrt(var) << " rel "
              << (sum - expect) / expect);
  REQUIRE(std::abs(sum - expect) <= bound);
  REQUIRE(std::abs(sum - expect) <= 5.0 * std::sqrt(var));
}

// Writes bodies as a noisy OBJ: per-face jittered duplicate vertices, faces with >= 4 vertices split in two.
std::string noisy_obj(const std::vector<ImportedBody>& bodies, double eps, std::uint64_t seed) {
  Rng rng(seed);
  std::ostringstream os;
  os.precision(12);
  long nv = 0;
  for (const auto& b : bodies) {
    os << "o " << b.name << "\n";
    const auto& p = b.shape;
    for (int f = 0; f < p.num_faces(); ++f) {
      const int m = p.face_size(f);
      const long base = nv;
      for (int k = 0; k < m; ++k) {
        const Vec3 x = p.vertex(p.face_vertex(f, k));
        os << "v " << x.x() + rng.uniform(-eps, eps) << " " << x.y() + rng.uniform(-eps, eps) << " "
           << x.z() + rng.uniform(-eps, eps) << "\n";
        ++nv;
      }
      if (m >= 4) {  // split along the diagonal 0–2: triangle (0,1,2) and the rest (0,2,...,m-1)
        os << "f " << base + 1 << "/1/1 " << base + 2 << "/1/1 " << base + 3 << "/1/1\n";
        os << "f";
        for (int k = 0; k < m; ++k)
          if (k != 1) os << " " << base + k + 1 - nv - 1;  // negative (relative) indices for this part
        os << "\n";
      } else {
        os << "f " << base + 1 << "//2 " << base + 2 << "//2 " << base + 3 << "//2\n";
      }
    }
  }
  return os.str();
}

std::string refusal(const std::string& obj) {
  std::istringstream in(obj);
  try {
    import_obj(in, {}, "test.obj");
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
}  // namespace

TEST_CASE("both shared Voronoi benchmark files import and tile the inflated box", "[geometry][obj]") {
  const double a = 0.15;
  const auto b512 = import_obj_file(kBench + "voronoi-box-512.obj");
  REQUIRE(b512.size() == 512);
  CHECK(b512[0].name == "cell0");
  CHECK(b512[0].line == 3);
  check_box_sum(b512, std::pow(8 * a, 3));
  const auto b2048 = import_obj_file(kBench + "voronoi-box-2048.obj");
  REQUIRE(b2048.size() == 2048);
  check_box_sum(b2048, 16 * a * 16 * a * 8 * a);
  // The clean file needs no repair beyond rounding: no faces merged; only genuine slivers narrower than
  // sliver_rel·D = 1e-4 D (tiny Voronoi faces, ~1 % of the cells have one) are dropped.
  int merged = 0, dropped = 0;
  for (const auto& b : b2048) {
    merged += b.merged_faces;
    dropped += b.dropped_faces;
  }
  CHECK(merged == 0);
  CHECK(dropped <= 2048 / 50);
}

TEST_CASE("a noisy copy is repaired to the same bodies", "[geometry][obj]") {
  const auto clean = import_obj_file(kBench + "voronoi-box-512.obj");
  const double eps = 2e-7;  // [m] per-coordinate jitter, ≈ 1e-6 of a cell size
  std::istringstream in(noisy_obj(clean, eps, 17));
  const auto noisy = import_obj(in, {}, "noisy.obj");
  REQUIRE(noisy.size() == clean.size());
  int split_merged = 0, duplicates = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    INFO(clean[i].name);
    REQUIRE(noisy[i].name == clean[i].name);
    const double bound = 3 * std::sqrt(3.0) * eps * surface_area(clean[i].shape);
    REQUIRE(std::abs(noisy[i].volume - clean[i].volume) <= bound);
    REQUIRE(noisy[i].shape.num_faces() == clean[i].shape.num_faces());
    REQUIRE(noisy[i].shape.num_vertices() == clean[i].shape.num_vertices());
    split_merged += noisy[i].merged_faces;
    duplicates += noisy[i].merged_vertices;
  }
  CHECK(split_merged > 0);
  CHECK(duplicates > 0);
}

TEST_CASE("OBJ syntax: slashes, negative and global indices give the same cube", "[geometry][obj]") {
  const std::string plain = std::string(kCube) +
                            "o cube\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";
  const std::string fancy = std::string("mtllib x.mtl\n") + kCube + "vt 0 0\nvn 0 0 1\no cube\ns off\n" +
                            "f 1/1/1 4/1/1 3/1/1 2/1/1\nf -4//1 -3//1 -2//1 -1//1\nf 1/1 2/1 6/1 5/1\n"
                            "f 3 4 8 7 # comment\nf 2 3 7 6\nf -8 -4 -1 -5\n";
  std::istringstream a(plain), b(fancy);
  const auto ca = import_obj(a), cb = import_obj(b);
  REQUIRE(ca.size() == 1);
  REQUIRE(cb.size() == 1);
  REQUIRE(std::abs(ca[0].volume - 1.0) < 1e-15);
  REQUIRE(std::abs(cb[0].volume - 1.0) < 1e-15);
  // Two objects, the second using vertices defined before the first `o`: indices are global.
  std::istringstream two(plain + "v 2 0 0\nv 3 0 0\nv 3 1 0\nv 2 1 0\nv 2 0 1\nv 3 0 1\nv 3 1 1\nv 2 1 1\n"
                                 "o cube2\nf 9 12 11 10\nf 13 14 15 16\nf 9 10 14 13\nf 11 12 16 15\n"
                                 "f 10 11 15 14\nf 9 13 16 12\n");
  const auto c2 = import_obj(two);
  REQUIRE(c2.size() == 2);
  REQUIRE(std::abs(c2[1].volume - 1.0) < 1e-15);
  REQUIRE(std::abs(c2[1].shape.vertex_mean().x() - 2.5) < 1e-15);
  // A cube wound clockwise throughout is accepted and flagged.
  std::istringstream cw(std::string(kCube) + "o cw\nf 2 3 4 1\nf 8 7 6 5\nf 5 6 2 1\nf 7 8 4 3\nf 6 7 3 2\nf 4 8 5 1\n");
  const auto ccw = import_obj(cw);
  REQUIRE(ccw[0].reoriented);
  REQUIRE(std::abs(ccw[0].volume - 1.0) < 1e-15);
}

TEST_CASE("unrepairable inputs are refused with the object named", "[geometry][obj]") {
  const std::string good_first = std::string(kCube) +
                                 "o fine\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";
  SECTION("open mesh") {
    const auto m = refusal(good_first + "o lidless\nf 1 4 3 2\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n");
    INFO(m);
    CHECK(m.find("'lidless' (line 16)") != std::string::npos);
    CHECK(m.find("open surface") != std::string::npos);
  }
  SECTION("non-convex L-shaped prism") {
    // L in the xy plane: (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), extruded z in [0,1]; the reflex corner (1,1).
    const std::string l =
        "o ell\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
        "v 0 0 1\nv 2 0 1\nv 2 1 1\nv 1 1 1\nv 1 2 1\nv 0 2 1\n"
        "f 6 5 4 3 2 1\nf 7 8 9 10 11 12\n"
        "f 1 2 8 7\nf 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 1 7 12\n";
    const auto m = refusal(l);
    INFO(m);
    CHECK(m.find("'ell' (line 1)") != std::string::npos);
    CHECK(m.find("non-convex") != std::string::npos);
  }
  SECTION("dented cube") {
    const auto m = refusal(
        "o dent\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 0.6 0.6 0.6\nv 0 1 1\n"
        "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n");
    INFO(m);
    CHECK(m.find("'dent' (line 1)") != std::string::npos);
    CHECK(m.find("non-convex") != std::string::npos);
  }
  SECTION("missing vertex index") {
    const auto m = refusal(good_first + "o broken\nf 1 4 3 99\n");
    INFO(m);
    CHECK(m.find("'broken' (line 16)") != std::string::npos);
    CHECK(m.find("missing vertex 99") != std::string::npos);
    const auto m2 = refusal(good_first + "o broken2\nf 1 4 //3 2\n");
    INFO(m2);
    CHECK(m2.find("'broken2' (line 16)") != std::string::npos);
    CHECK(m2.find("missing or malformed vertex index") != std::string::npos);
    const auto m3 = refusal(good_first + "o broken3\nf 1 4 3 -20\n");
    CHECK(m3.find("'broken3'") != std::string::npos);
  }
  SECTION("over capacity") {
    // A right prism over a regular 40-gon: 80 vertices and 42 faces exceed 48 / 32.
    std::ostringstream os;
    os << "o disc\n";
    for (int z = 0; z < 2; ++z)
      for (int k = 0; k < 40; ++k)
        os << "v " << std::cos(2 * M_PI * k / 40) << " " << std::sin(2 * M_PI * k / 40) << " " << z << "\n";
    os << "f";
    for (int k = 39; k >= 0; --k) os << " " << k + 1;
    os << "\nf";
    for (int k = 0; k < 40; ++k) os << " " << 41 + k;
    os << "\n";
    for (int k = 0; k < 40; ++k)
      os << "f " << k + 1 << " " << (k + 1) % 40 + 1 << " " << (k + 1) % 40 + 41 << " " << k + 41 << "\n";
    const auto m = refusal(os.str());
    INFO(m);
    CHECK(m.find("'disc' (line 1)") != std::string::npos);
    CHECK(m.find("over capacity") != std::string::npos);
  }
  SECTION("zero volume") {
    const auto m = refusal("o flat\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 4 3 2 1\n");
    INFO(m);
    CHECK(m.find("'flat' (line 1)") != std::string::npos);
    CHECK(m.find("zero volume") != std::string::npos);
  }
}

TEST_CASE("importing the same file twice gives every body bit for bit", "[geometry][obj]") {
  const auto a = import_obj_file(kBench + "voronoi-box-512.obj");
  std::size_t differing = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const auto b = import_obj_file(kBench + "voronoi-box-512.obj");
    REQUIRE(b.size() == a.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      const ConvexPolyhedron& p = a[k].shape;
      const ConvexPolyhedron& q = b[k].shape;
      bool same = p.num_vertices() == q.num_vertices() && p.num_faces() == q.num_faces();
      for (int i = 0; same && i < p.num_vertices(); ++i) same = p.vertex(i) == q.vertex(i);
      for (int f = 0; same && f < p.num_faces(); ++f) {
        same = p.normal(f) == q.normal(f) && p.plane_distance(f, Vec3::Zero()) == q.plane_distance(f, Vec3::Zero()) &&
               p.face_size(f) == q.face_size(f);
        for (int m = 0; same && m < p.face_size(f); ++m) same = p.face_vertex(f, m) == q.face_vertex(f, m);
      }
      differing += !same;
    }
  }
  INFO(differing << " body imports differ from the first import");
  CHECK(differing == 0);
}
