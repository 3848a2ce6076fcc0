// OBJ objects, groups, materials, smoothing groups and material libraries: kept through read and write, carried to
// every piece when faces are split (checked by geometry: each piece lies inside the face whose tags it has), and
// the library referenced relative to the output or copied beside it.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace texmap {
namespace {

const char* kTwoQuads =
    "mtllib mats.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
    "f 1 2 3\n"  // before any statement: in none
    "o Left\ng left wall\nusemtl Wood\ns 1\nf 1 3 4\n"
    "o Right\ng right\nusemtl Stone\ns off\nf 2 5 6 3\n";

std::string tag(const Mesh& m, size_t f, int kind) {
  const int i = m.groups.face.at(f)[kind];
  return i < 0 ? "-" : m.groups.names[kind][static_cast<size_t>(i)];
}

TEST(ObjGroups, ReadAndWrittenBack) {
  test::TempDir d;
  test::write_text(d.file("a.obj"), kTwoQuads);
  test::write_text(d.file("mats.mtl"), "newmtl Wood\nnewmtl Stone\n");
  Warnings w;
  const Mesh m = read_mesh(d.file("a.obj"), w);
  for (const auto& x : w.items) EXPECT_EQ(x.message.find("not kept"), std::string::npos) << x.message;
  ASSERT_EQ(m.groups.face.size(), 3u);
  EXPECT_EQ(m.groups.mtllibs, std::vector<std::string>{"mats.mtl"});
  EXPECT_EQ(tag(m, 0, FaceGroups::Object), "-");
  EXPECT_EQ(tag(m, 1, FaceGroups::Object), "Left");
  EXPECT_EQ(tag(m, 1, FaceGroups::Group), "left wall");
  EXPECT_EQ(tag(m, 1, FaceGroups::Material), "Wood");
  EXPECT_EQ(tag(m, 1, FaceGroups::Smoothing), "1");
  EXPECT_EQ(tag(m, 2, FaceGroups::Material), "Stone");
  EXPECT_EQ(tag(m, 2, FaceGroups::Smoothing), "-");  // s off
  // Written elsewhere: the library named relative to the output; read back, the same tags per face.
  std::filesystem::create_directory(d.file("out"));
  write_mesh(m, d.file("out/b.obj"));
  const std::string text = test::read_text(d.file("out/b.obj"));
  EXPECT_NE(text.find("mtllib ../mats.mtl\n"), std::string::npos) << text;
  const Mesh back = read_mesh(d.file("out/b.obj"), w);
  ASSERT_EQ(back.groups.face.size(), 3u);
  for (size_t f = 0; f < 3; ++f)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(tag(back, f, k), tag(m, f, k)) << f << " " << k;
  // Copied beside the output instead.
  WriteOptions o;
  o.copy_materials = true;
  const WriteReport r = write_mesh(m, d.file("out/c.obj"), o);
  EXPECT_EQ(test::read_text(d.file("out/mats.mtl")), "newmtl Wood\nnewmtl Stone\n");
  EXPECT_NE(test::read_text(d.file("out/c.obj")).find("mtllib mats.mtl\n"), std::string::npos);
  // Never over a different file of that name.
  std::filesystem::create_directory(d.file("other"));
  test::write_text(d.file("other/mats.mtl"), "newmtl Mine\n");
  EXPECT_THROW(write_mesh(m, d.file("other/c.obj"), o), MeshError);
  EXPECT_EQ(test::read_text(d.file("other/mats.mtl")), "newmtl Mine\n");
  // A format without groups says so.
  const WriteReport p = write_mesh(m, d.file("out/c.ply"));
  bool said = false;
  for (const auto& n : p.notes) said |= n.find("groups") != std::string::npos;
  EXPECT_TRUE(said);
}

// A quad sphere whose upper half is in group "north" with material Ice and lower half "south" with Rock, projected
// with --max-uv-error so its faces split many times: every output face lies in the hemisphere its tags name.
TEST(ObjGroups, SplitFacesKeepTheirFacesTags) {
  test::TempDir d;
  std::ostringstream obj;
  const int seg = 8, rings = 6;
  obj << "v 0 0 1\n";
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < seg; ++s) {
      const double th = M_PI * r / rings, ph = 2 * M_PI * s / seg;
      obj << "v " << std::sin(th) * std::cos(ph) << " " << std::sin(th) * std::sin(ph) << " " << std::cos(th) << "\n";
    }
  obj << "v 0 0 -1\n";
  const int south = 1 + (rings - 1) * seg + 1;
  auto ring = [&](int r, int s) { return 2 + (r - 1) * seg + (s % seg); };
  for (int half = 0; half < 2; ++half) {
    obj << (half == 0 ? "g north\nusemtl Ice\n" : "g south\nusemtl Rock\n");
    for (int s = 0; s < seg; ++s) {
      if (half == 0) obj << "f 1 " << ring(1, s) << " " << ring(1, s + 1) << "\n";
      else obj << "f " << ring(rings - 1, s) << " " << south << " " << ring(rings - 1, s + 1) << "\n";
    }
    for (int r = 1; r + 1 < rings; ++r) {
      if ((r < rings / 2) != (half == 0)) continue;
      for (int s = 0; s < seg; ++s)
        obj << "f " << ring(r, s) << " " << ring(r + 1, s) << " " << ring(r + 1, s + 1) << " " << ring(r, s + 1) << "\n";
    }
  }
  test::write_text(d.file("s.obj"), obj.str());
  auto r = test::run(TEXMAP_BINARY, "project " + d.file("s.obj") + " -o " + d.file("p.obj") + " --onto sphere --max-uv-error 0.0005");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Warnings w;
  const Mesh in = read_mesh(d.file("s.obj"), w), out = read_mesh(d.file("p.obj"), w);
  ASSERT_GT(out.om.n_faces(), 2 * in.om.n_faces());  // it did split
  ASSERT_EQ(out.groups.face.size(), out.om.n_faces());
  for (auto f : out.om.faces()) {
    Vec3d c(0, 0, 0);
    int n = 0;
    for (auto v : out.om.fv_range(f)) c += out.om.point(v), ++n;
    c /= n;
    const bool north = c[2] > 0;
    EXPECT_EQ(tag(out, static_cast<size_t>(f.idx()), FaceGroups::Group), north ? "north" : "south") << f.idx();
    EXPECT_EQ(tag(out, static_cast<size_t>(f.idx()), FaceGroups::Material), north ? "Ice" : "Rock") << f.idx();
  }
}

}  // namespace
}  // namespace texmap
