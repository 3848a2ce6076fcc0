// texmap patch, displace --limit and bump --limit end to end: counts, the atlas in the report, closed forms for the
// displaced and bumped limit surface, and bad input.
#include "mapping/patch/bezier_patches.h"
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

Mesh read(const std::string& path) {
  Warnings w;
  return read_mesh(path, w);
}

TEST(CliPatch, CubeAtUniformRateIsClosedAndItsTilesAreInTheReport) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "patch " + kData + "/cube.obj -o " + d.file("c.obj") + " --rate 4 --atlas-size 1024 --gutter 8 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& p = j["patch"];
  EXPECT_EQ(p["kind"], "catmark");
  EXPECT_EQ(p["faces_in"], 6);
  EXPECT_EQ(p["faces_out"], 6 * 2 * 16);
  EXPECT_EQ(p["irregular_faces"], 6);  // every face of a cube touches a valence-3 vertex
  const auto& tiles = p["atlas"]["tiles"];
  ASSERT_EQ(tiles.size(), 6u);
  const Mesh m = read(d.file("c.obj"));
  // 8 + 12 x 3 + 6 x 9 points, shared: a closed surface.
  EXPECT_EQ(m.om.n_vertices(), 98u);
  for (auto e : m.om.edges()) ASSERT_FALSE(m.om.is_boundary(e));
  EXPECT_TRUE(m.attrs.corner_uvs);
  EXPECT_TRUE(m.attrs.vertex_normals);
  // Every UV lies in one of the listed tiles, the tiles 8 texels apart.
  for (auto h : m.om.halfedges()) {
    if (m.om.is_boundary(h)) continue;
    const Vec2d uv = m.om.texcoord2D(h);
    int in = 0;
    for (const auto& t : tiles)
      in += uv[0] >= t["u0"].get<double>() && uv[0] <= t["u1"].get<double>() && uv[1] >= t["v0"].get<double>() &&
            uv[1] <= t["v1"].get<double>();
    ASSERT_EQ(in, 1);
  }
  EXPECT_NEAR((tiles[1]["u0"].get<double>() - tiles[0]["u1"].get<double>()) * 1024, 8, 1e-9);
}

TEST(CliPatch, PlyCarriesDerivativesAndToleranceIsMet) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("t.ply") + " --tolerance 0.002 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["patch"]["mode"], "tolerance");
  EXPECT_EQ(j["patch"]["tolerance_reached"], true);
  EXPECT_LE(j["patch"]["largest_error_at_test_points"].get<double>(), 0.002);
  const std::string head = test::read_text(d.file("t.ply")).substr(0, 800);
  EXPECT_NE(head.find("property double du_x"), std::string::npos);
  EXPECT_NE(head.find("property double dv_z"), std::string::npos);
  // Both at once is a usage error.
  EXPECT_EQ(test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("x.ply") + " --rate 3 --tolerance 0.01").exit_code, 2);
}

TEST(CliPatch, FaceVaryingUVsStayWithinTheCagesUVs) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "patch " + kData + "/cube.obj -o " + d.file("f.obj") + " --uv face-varying --fvar-linear all --rate 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh in = read(kData + "/cube.obj"), out = read(d.file("f.obj"));
  Vec2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (auto h : in.om.halfedges())
    if (!in.om.is_boundary(h)) lo.minimize(in.om.texcoord2D(h)), hi.maximize(in.om.texcoord2D(h));
  for (auto h : out.om.halfedges()) {
    if (out.om.is_boundary(h)) continue;
    const Vec2d uv = out.om.texcoord2D(h);
    EXPECT_TRUE(uv[0] >= lo[0] - 1e-12 && uv[0] <= hi[0] + 1e-12 && uv[1] >= lo[1] - 1e-12 && uv[1] <= hi[1] + 1e-12);
  }
  // A cage without UVs cannot give face-varying UVs: exit 1, the file named.
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("g.obj") + " --uv face-varying");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("torus.off"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("g.obj")));
}

TEST(CliPatch, BadInputIsNamedAndNothingIsWritten) {
  test::TempDir d;
  // A pentagon under --scheme loop: refused with the face named.
  test::write_text(d.file("penta.obj"), "v 0 0 0\nv 1 0 0\nv 1.3 1 0\nv 0.5 1.6 0\nv -0.3 1 0\nf 1 2 3 4 5\n");
  auto r = test::run(TEXMAP_BINARY, "patch " + d.file("penta.obj") + " -o " + d.file("o.obj") + " --scheme loop");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("penta.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("face 0 has 5 vertices"), std::string::npos) << r.err;
  // A truncated .bpt: file and line.
  test::write_text(d.file("t.bpt"), "2\n3 3\n0 0 0\n");
  r = test::run(TEXMAP_BINARY, "patch " + d.file("t.bpt") + " -o " + d.file("o.obj"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("t.bpt"), std::string::npos) << r.err;
  // Atlas too small: the size that fits is suggested.
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("o.obj") + " --atlas-size 16 --gutter 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--atlas-size"), std::string::npos) << r.err;
  // Output = input refused.
  test::write_text(d.file("q.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  EXPECT_EQ(test::run(TEXMAP_BINARY, "patch " + d.file("q.obj") + " -o " + d.file("q.obj")).exit_code, 2);
  EXPECT_FALSE(test::file_exists(d.file("o.obj")));
}

TEST(CliPatch, BezierPatchSetFromBpt) {
  test::TempDir d;
  // A quarter dome with its top row collapsed (a lid), and its mirror image sharing an edge.
  // The cubic quarter circle's control polygon (exact 0 and 1 at the ends, so the shared edge matches bit for bit).
  const double cs[4][2] = {{1, 0}, {1, 0.55}, {0.55, 1}, {0, 1}};
  std::vector<BezierPatch> ps(2);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double r = i / 3.0;
      const Vec3d p(r * cs[j][0], r * cs[j][1], 1 - r * r);
      ps[0].cp[i][j] = p;
      ps[1].cp[i][j] = Vec3d(-p[1], p[0], p[2]);  // rotated by 90 degrees: its column 0 is patch 0's column 3
    }
  write_bpt(ps, d.file("lid.bpt"));
  auto r = test::run(TEXMAP_BINARY, "patch " + d.file("lid.bpt") + " -o " + d.file("lid.obj") + " --rate 6 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["patch"]["kind"], "bezier");
  EXPECT_EQ(j["patch"]["collapsed_edges"], 1);  // both patches collapse onto the same apex edge key
  EXPECT_EQ(j["patch"]["degenerate_normals"], 0);
  const Mesh m = read(d.file("lid.obj"));
  // 2 x 49 points; each collapsed row's 7 are the one apex; the shared edge's 7 (one of them the apex) are made once.
  size_t apex = 0;
  for (auto v : m.om.vertices()) apex += m.om.point(v) == Vec3d(0, 0, 1);
  EXPECT_EQ(apex, 1u);
  EXPECT_EQ(m.om.n_vertices(), 2u * 49 - 2 * 7 + 1 - 6);
  // Boundary: the rim (2 x 6 segments) and the two free sides (2 x 6); the shared side is interior.
  size_t boundary = 0;
  for (auto e : m.om.edges()) boundary += m.om.is_boundary(e);
  EXPECT_EQ(boundary, 24u);
}

Image constant_map(float value) {
  Image h;
  h.width = h.height = 4, h.channels = 1;
  h.texels.assign(16, value);
  return h;
}

TEST(CliPatch, DisplaceLimitMovesEveryPointAlongTheLimitNormal) {
  test::TempDir d;
  write_image(constant_map(0.75f), d.file("h.exr"));
  auto r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("lim.obj") + " --rate 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run(TEXMAP_BINARY, "displace --limit " + kData + "/torus.off -o " + d.file("disp.obj") + " --map " + d.file("h.exr") +
                                   " --scale 0.2 --midlevel 0.25 --rate 5 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["displace"]["surface"], "limit");
  const Mesh a = read(d.file("lim.obj")), b = read(d.file("disp.obj"));
  ASSERT_EQ(a.om.n_vertices(), b.om.n_vertices());
  ASSERT_TRUE(a.attrs.vertex_normals);
  // d = 0.2 x (0.75 - 0.25) = 0.1 along the unit limit normal, at every point.
  double worst = 0;
  for (auto v : a.om.vertices()) {
    const Vec3d want = a.om.point(v) + 0.1 * a.om.normal(v);
    worst = std::max(worst, (b.om.point(OpenMesh::VertexHandle(v.idx())) - want).norm());
  }
  EXPECT_LT(worst, 1e-9);
  // Without --rate: the default tolerance, reached.
  r = test::run(TEXMAP_BINARY, "displace --limit " + kData + "/torus.off -o " + d.file("t.obj") + " --map " + d.file("h.exr") + " --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["displace"]["tolerance_reached"], true);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "displace --limit " + kData + "/torus.off -o " + d.file("u.obj") + " --map " + d.file("h.exr") +
                                         " --onto sphere").exit_code, 2);
}

TEST(CliPatch, BumpLimitTiltsNormalsAsTheRampsSlope) {
  test::TempDir d;
  // One flat unit quad under the bilinear scheme: Du = (1,0,0), Dv = (0,1,0). A ramp B(u) = u (texel centres at
  // (i + 0.5) / W hold (i + 0.5) / W, so the bilinear reconstruction is exactly u inside the image), sampled
  // bilinearly so the central differences are exact: what is tested is the frame O_u, O_v from Du, Dv and the atlas.
  test::write_text(d.file("q.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  Image h;
  h.width = 256, h.height = 256, h.channels = 1;
  h.texels.resize(256 * 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) h.at(x, y, 0) = static_cast<float>((x + 0.5) / 256);
  write_image(h, d.file("ramp.exr"));
  auto r = test::run(TEXMAP_BINARY, "bump --limit " + d.file("q.obj") + " --scheme bilinear --map " + d.file("ramp.exr") +
                                        " --scale 0.3 --rate 4 --filter bilinear --atlas-size 256 --atlas-gutter 64 -o " + d.file("b.obj") + " --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& tile = j["patch"]["atlas"]["tiles"][0];
  const double w = tile["u1"].get<double>() - tile["u0"].get<double>();
  EXPECT_NEAR(w, 192.0 / 256, 1e-12);
  // The surface z = 0.3 B(u(x)) = 0.3 (u0 + w x) has slope 0.3 w in x: normal (-0.3 w, 0, 1), normalized.
  const Vec3d want = Vec3d(-0.3 * w, 0, 1).normalized();
  const Mesh m = read(d.file("b.obj"));
  double worst = 0;
  ASSERT_TRUE(m.attrs.vertex_normals || m.attrs.corner_normals);
  if (m.attrs.vertex_normals)
    for (auto v : m.om.vertices()) worst = std::max(worst, (m.om.normal(v) - want).norm());
  else
    for (auto he : m.om.halfedges())
      if (!m.om.is_boundary(he)) worst = std::max(worst, (m.om.normal(he) - want).norm());
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "bump " + kData + "/cube.obj --map " + d.file("ramp.exr") + " --rate 3 -o " + d.file("x.obj")).exit_code, 2);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// OpenSubdiv's crease tags in OBJ: an infinitely sharp crease loop around a cube's top face makes the limit along it
// the uniform cubic B-spline of the loop's four vertices, so a top corner's limit is (P_prev + 4 P + P_next) / 6.
TEST(CliPatch, CreaseTagsFromObjShapeTheLimitAndRoundTrip) {
  test::TempDir d;
  const std::string cube =
      "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
      "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  test::write_text(d.file("c.obj"), cube + "t crease 2/1/0 4 5 10\nt crease 2/1/0 5 6 10\nt crease 2/1/0 6 7 10\nt crease 2/1/0 7 4 10\n");
  auto r = test::run(TEXMAP_BINARY, "patch " + d.file("c.obj") + " -o " + d.file("out.obj") + " --rate 2 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["patch"]["crease_edges"], 4);
  const Mesh m = read(d.file("out.obj"));
  double best = 1e9;
  for (auto v : m.om.vertices()) best = std::min(best, (m.om.point(v) - Vec3d(1.0 / 3, 1.0 / 3, 0.5)).norm());
  EXPECT_LT(best, 1e-12);
  // Without the tags the corner is pulled inside further (the smooth limit).
  test::write_text(d.file("s.obj"), cube);
  ASSERT_EQ(test::run(TEXMAP_BINARY, "patch " + d.file("s.obj") + " -o " + d.file("smooth.obj") + " --rate 2").exit_code, 0);
  const Mesh sm = read(d.file("smooth.obj"));
  best = 1e9;
  for (auto v : sm.om.vertices()) best = std::min(best, (sm.om.point(v) - Vec3d(1.0 / 3, 1.0 / 3, 0.5)).norm());
  EXPECT_GT(best, 0.05);
  // convert keeps the tags in OBJ; a bad index is an error naming the file.
  ASSERT_EQ(test::run(TEXMAP_BINARY, "convert " + d.file("c.obj") + " " + d.file("back.obj")).exit_code, 0);
  EXPECT_EQ(read(d.file("back.obj")).sharpness.crease_edges.size(), 4u);
  test::write_text(d.file("bad.obj"), cube + "t crease 2/1/0 4 99 10\n");
  r = test::run(TEXMAP_BINARY, "patch " + d.file("bad.obj") + " -o " + d.file("x.obj"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("crease 0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(CliPatch, QuadsAndTheFaceLimit) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("q.obj") + " --rate 3 --quads --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["patch"]["facets"], "quads");
  const Mesh m = read(d.file("q.obj"));
  EXPECT_EQ(m.om.n_faces(), 288u * 9);
  for (auto f : m.om.faces()) ASSERT_EQ(m.om.valence(f), 4u);
  // A rate that would make far too many faces is refused before any work (exit 2, nothing written).
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("big.obj") + " --rate 4000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-faces"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("big.obj")));
  // A tolerance that cannot be met within the limit stops with a warning and says so in the report.
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("t.obj") + " --tolerance 1e-9 --max-faces 20000 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["patch"]["tolerance_reached"], false);
  EXPECT_EQ(j["patch"]["stopped_at_max_faces"], true);
  EXPECT_LE(j["patch"]["faces_out"].get<size_t>(), 20000u);  // a limit, never passed
  EXPECT_EQ(j["patch"]["stop_reason"], "face limit");
  EXPECT_NE(r.err.find("NOT reached"), std::string::npos) << r.err;
  // The round limit: one round of raising rates, then the reason and the rate of the first round's growth.
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("r.obj") + " --tolerance 1e-5 --max-rounds 1 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto k = nlohmann::json::parse(r.out);
  EXPECT_EQ(k["patch"]["stop_reason"], "round limit");
  EXPECT_EQ(k["patch"]["rounds"], 1);
  EXPECT_EQ(k["patch"]["tolerance_reached"], false);
  EXPECT_GT(k["patch"]["largest_error_at_test_points"].get<double>(), 1e-5);
  EXPECT_NE(r.err.find("--max-rounds"), std::string::npos) << r.err;
  // Reached: the reason says so.
  r = test::run(TEXMAP_BINARY, "patch " + kData + "/torus.off -o " + d.file("ok.obj") + " --tolerance 0.01 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["patch"]["stop_reason"], "tolerance reached");
}

}  // namespace
}  // namespace texmap
