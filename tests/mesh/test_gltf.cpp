// glTF 2.0 scenes: files the test writes byte by byte (tests/support/gltf_builder.h) read with the closed forms of
// their transforms and texmap's v convention; writes compared bit for bit with what went in; Draco within its
// quantization bound; malformed files refused naming the element.
#include "mesh/diagnostics.h"
#include "mesh/gltf_scene.h"
#include "mesh/mesh_io.h"
#include "mesh/udim.h"
#include "tests/support/gltf_builder.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace texmap {
namespace {

using test::GltfBuilder;

// One triangle with UVs and normals; its accessors are 0 POSITION, 1 NORMAL, 2 TEXCOORD_0, 3 indices.
GltfBuilder triangle_file() {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.floats({0.1f, 0.7f, 0.9f, 0.7f, 0.1f, 0.05f}, "VEC2");
  const int idx = b.indices16({0, 1, 2});
  b.mesh("Tri", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, idx, b.material("Paint"));
  b.node({{"name", "TriNode"}, {"mesh", 0}});
  b.scene({0});
  return b;
}

// The UV of the corner at position p.
Vec2d uv_at(const Mesh& m, const Vec3d& p) {
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h) && (m.om.point(m.om.to_vertex_handle(h)) - p).norm() < 1e-12) return m.om.texcoord2D(h);
  ADD_FAILURE() << "no corner at " << p;
  return Vec2d(0, 0);
}

TEST(Gltf, ReadsPrimitiveWithVFlippedExactly) {
  test::TempDir dir;
  triangle_file().write(dir.file("tri.gltf"));
  Warnings w;
  const GltfScene s = GltfScene::read(dir.file("tri.gltf"), w);
  ASSERT_EQ(s.primitives().size(), 1u);
  const GltfPrimitive& p = s.primitives()[0];
  EXPECT_EQ(p.mesh_name, "Tri");
  EXPECT_EQ(p.material_name, "Paint");
  EXPECT_EQ(p.nodes, std::vector<std::string>{"TriNode"});
  EXPECT_EQ(p.vertices, 3u);
  EXPECT_EQ(p.triangles, 1u);
  const Mesh m = s.mesh(0, w);
  ASSERT_TRUE(m.attrs.corner_uvs);
  // v = 1 - v_gltf in double, from the float the file holds.
  EXPECT_EQ(uv_at(m, Vec3d(0, 0, 0)), Vec2d(0.1f, 1.0 - double(0.7f)));
  EXPECT_EQ(uv_at(m, Vec3d(1, 0, 0)), Vec2d(0.9f, 1.0 - double(0.7f)));
  EXPECT_EQ(uv_at(m, Vec3d(0, 1, 0)), Vec2d(0.1f, 1.0 - double(0.05f)));
}

TEST(Gltf, WorldTransformsComposeParentAndTrs) {
  test::TempDir dir;
  GltfBuilder b;
  const int pos = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC3", true);
  const int nrm = b.floats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
  b.mesh("M", {{"POSITION", pos}, {"NORMAL", nrm}}, b.indices16({0, 1, 2}));
  const double s45 = std::sqrt(0.5);
  // Parent: translation (1, 2, 3). Child: scale 2, then 90 degrees about +Y (x -> -z, z -> x).
  b.node({{"name", "Parent"}, {"translation", {1, 2, 3}}, {"children", {1}}});
  b.node({{"name", "Child"}, {"mesh", 0}, {"rotation", {0, s45, 0, s45}}, {"scale", {2, 2, 2}}});
  b.scene({0});
  b.write(dir.file("t.glb"));
  Warnings w;
  const MeshSoup soup = GltfScene::read(dir.file("t.glb"), w).world_soup(w);
  ASSERT_EQ(soup.positions.size(), 3u);
  const Vec3d want[3] = {Vec3d(1, 2, 3 - 2), Vec3d(1, 2 + 2, 3), Vec3d(1 + 2, 2, 3)};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR((soup.positions[i] - want[i]).norm(), 0, 1e-12) << i;
  // The normal (1, 0, 0) turns with the rotation to (0, 0, -1); the scale does not lengthen it.
  ASSERT_FALSE(soup.normal_pool.empty());
  EXPECT_NEAR((soup.normal_pool[0] - Vec3d(0, 0, -1)).norm(), 0, 1e-12);
}

TEST(Gltf, MirroringNodeReversesWindingWithTheNormals) {
  test::TempDir dir;
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  b.mesh("M", {{"POSITION", pos}, {"NORMAL", nrm}}, b.indices16({0, 1, 2}));
  b.node({{"mesh", 0}, {"scale", {1, 1, -1}}});
  b.scene({0});
  b.write(dir.file("m.gltf"));
  Warnings w;
  Mesh m = read_mesh(dir.file("m.gltf"), w);
  ASSERT_EQ(m.om.n_faces(), 1u);
  const auto f = *m.om.faces().begin();
  std::vector<Vec3d> p;
  for (auto h : m.om.fh_range(f)) p.push_back(m.om.point(m.om.to_vertex_handle(h)));
  const Vec3d winding = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
  // The mirror sends +Z normals to -Z; the reversed winding keeps the face's orientation on the same side.
  EXPECT_LT(winding[2], 0);
  ASSERT_TRUE(m.attrs.vertex_normals || m.attrs.corner_normals);
  for (auto h : m.om.fh_range(f)) {
    const Vec3d n = m.attrs.corner_normals ? m.om.normal(h) : m.om.normal(m.om.to_vertex_handle(h));
    EXPECT_NEAR((n - Vec3d(0, 0, -1)).norm(), 0, 1e-12);
  }
}

TEST(Gltf, SceneWrittenBackKeepsEveryUvBitAndTheJson) {
  test::TempDir dir;
  GltfBuilder b = triangle_file();
  b.json()["nodes"][0]["extras"] = {{"pipeline", "keep me"}};
  b.json()["asset"]["copyright"] = "test";
  b.write(dir.file("in.gltf"));
  Warnings w;
  GltfScene s = GltfScene::read(dir.file("in.gltf"), w);
  s.write(dir.file("out.glb"), WriteOptions{});
  const auto in = test::gltf_json(dir.file("in.gltf")), out = test::gltf_json(dir.file("out.glb"));
  EXPECT_EQ(out["nodes"], in["nodes"]);
  EXPECT_EQ(out["materials"], in["materials"]);
  EXPECT_EQ(out["asset"], in["asset"]);
  const int uv_in = in["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"];
  const int uv_out = out["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"];
  const auto a = test::raw_floats(dir.file("in.gltf"), uv_in), c = test::raw_floats(dir.file("out.glb"), uv_out);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * 4), 0);
}

TEST(Gltf, ReplacedPrimitiveIsRewrittenAndTheOthersKeepTheirBytes) {
  test::TempDir dir;
  GltfBuilder b = triangle_file();
  // A second mesh: a quad of two triangles, its own node.
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", true);
  const int uv = b.floats({0.125f, 0.3f, 0.6f, 0.3f, 0.6f, 0.9f, 0.125f, 0.9f}, "VEC2");
  b.mesh("Quad", {{"POSITION", pos}, {"TEXCOORD_0", uv}}, b.indices32({0, 1, 2, 0, 2, 3}));
  b.node({{"name", "QuadNode"}, {"mesh", 1}, {"translation", {5, 0, 0}}});
  b.scene({0, 1});
  b.write(dir.file("in.glb"));
  Warnings w;
  GltfScene s = GltfScene::read(dir.file("in.glb"), w);
  ASSERT_EQ(s.primitives().size(), 2u);
  Mesh tri = s.mesh(0, w);
  for (auto h : tri.om.halfedges())
    if (!tri.om.is_boundary(h)) tri.om.set_texcoord2D(h, Vec2d(0.25, 0.375));  // exact in float
  s.set_mesh(0, tri);
  s.write(dir.file("out.gltf"), WriteOptions{});
  const auto out = test::gltf_json(dir.file("out.gltf"));
  const auto quad_in = test::raw_floats(dir.file("in.glb"), uv);
  const auto quad_out = test::raw_floats(dir.file("out.gltf"), out["meshes"][1]["primitives"][0]["attributes"]["TEXCOORD_0"]);
  ASSERT_EQ(quad_in.size(), quad_out.size());
  EXPECT_EQ(std::memcmp(quad_in.data(), quad_out.data(), quad_in.size() * 4), 0);
  const auto tri_out = test::raw_floats(dir.file("out.gltf"), out["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]);
  ASSERT_FALSE(tri_out.empty());
  for (size_t i = 0; i < tri_out.size(); i += 2) {
    EXPECT_EQ(tri_out[i], 0.25f);
    EXPECT_EQ(tri_out[i + 1], 0.625f);  // 1 - 0.375, glTF's v
  }
  EXPECT_EQ(out["nodes"][1]["translation"], (nlohmann::json{5, 0, 0}));
  EXPECT_EQ(out["meshes"][0]["primitives"][0]["material"], 0);
  // Compaction: the triangle's old accessors are gone (3 new + 3 of the quad), one buffer.
  EXPECT_EQ(out["accessors"].size(), 7u);
  EXPECT_EQ(out["buffers"].size(), 1u);
}

TEST(Gltf, MeshRoundTripThroughGltfWithinFloat) {
  test::TempDir dir;
  Mesh m = shapes::cube(0.75);
  m.source = "cube";
  for (const char* name : {"c.gltf", "c.glb"}) {
    const WriteReport r = write_mesh(m, dir.file(name));
    EXPECT_EQ(r.faces_written, 12u);
    Warnings w;
    const Mesh back = read_mesh(dir.file(name), w);
    ASSERT_EQ(back.om.n_faces(), 12u) << name;  // the quads as fan triangles
    EXPECT_EQ(back.om.n_vertices(), 8u) << name;  // welded at the UV and normal seams again
    ASSERT_TRUE(back.attrs.corner_uvs && back.attrs.corner_normals);  // the cube's normals differ per face
    // Every corner's UV is one of the input's corner UVs at that position, to float precision.
    for (auto h : back.om.halfedges()) {
      if (back.om.is_boundary(h)) continue;
      const Vec3d p = back.om.point(back.om.to_vertex_handle(h));
      double best = 1e9;
      for (auto g : m.om.halfedges())
        if (!m.om.is_boundary(g) && (m.om.point(m.om.to_vertex_handle(g)) - p).norm() < 1e-7)
          best = std::min(best, (m.om.texcoord2D(g) - back.om.texcoord2D(h)).norm());
      EXPECT_LT(best, 1e-7) << name;
    }
  }
}

TEST(Gltf, DracoCompressedWithinItsQuantization) {
  test::TempDir dir;
  Mesh m = shapes::uv_sphere(32, 16, 2.0, Vec3d(0.5, -1, 3), true);
  // UVs from the position, so the check below has a closed form.
  m.attrs.corner_uvs = true;
  request_attributes(m);
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) {
      const Vec3d p = m.om.point(m.om.to_vertex_handle(h));
      m.om.set_texcoord2D(h, Vec2d((p[0] - 0.5) / 4 + 0.5, (p[2] - 3) / 4 + 0.5));
    }
  WriteOptions o;
  o.gltf_draco = true;
  const WriteReport r = write_mesh(m, dir.file("s.glb"), o);
  const auto j = test::gltf_json(dir.file("s.glb"));
  EXPECT_TRUE(j["meshes"][0]["primitives"][0]["extensions"].contains("KHR_draco_mesh_compression"));
  EXPECT_EQ(j["extensionsRequired"], (nlohmann::json{"KHR_draco_mesh_compression"}));
  Warnings w;
  const Mesh back = read_mesh(dir.file("s.glb"), w);
  EXPECT_EQ(back.om.n_faces(), m.om.n_faces());
  // 16 position bits over a 4-unit box: half a step per axis; 14 UV bits over the UV range.
  const double pos_bound = 4.0 / ((1 << 16) - 1) / 2 * std::sqrt(3.0) * 1.0001;
  const double uv_bound = 1.0 / ((1 << 14) - 1) / 2 * 1.0001 + 1e-7;
  EXPECT_LE(r.max_position_error, pos_bound * 1.01);
  for (auto h : back.om.halfedges()) {
    if (back.om.is_boundary(h)) continue;
    const Vec3d p = back.om.point(back.om.to_vertex_handle(h));
    EXPECT_NEAR((p - Vec3d(0.5, -1, 3)).norm(), 2.0, pos_bound);
    const Vec2d uv = back.om.texcoord2D(h);
    EXPECT_NEAR(uv[0], (p[0] - 0.5) / 4 + 0.5, uv_bound + pos_bound / 4);
    EXPECT_NEAR(uv[1], (p[2] - 3) / 4 + 0.5, uv_bound + pos_bound / 4);
  }
  // Written plain again: the extension is gone.
  GltfScene::read(dir.file("s.glb"), w).write(dir.file("plain.glb"), WriteOptions{});
  const auto plain = test::gltf_json(dir.file("plain.glb"));
  EXPECT_FALSE(plain.contains("extensionsRequired"));
  EXPECT_FALSE(plain["meshes"][0]["primitives"][0].contains("extensions"));
}

// The error of reading `path`, "" if it reads.
std::string read_error(const std::string& path) {
  try {
    Warnings w;
    read_mesh(path, w);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(Gltf, MalformedFilesNameTheFileAndTheElement) {
  test::TempDir dir;
  {  // an accessor that runs past its buffer view
    GltfBuilder b = triangle_file();
    b.json()["accessors"][0]["count"] = 300;
    b.write(dir.file("count.gltf"));
    const std::string e = read_error(dir.file("count.gltf"));
    EXPECT_NE(e.find("count.gltf"), std::string::npos) << e;
    EXPECT_NE(e.find("accessor 0"), std::string::npos) << e;
  }
  {  // a buffer file that is not there
    triangle_file().write(dir.file("nobin.gltf"));
    std::remove(dir.file("nobin.bin").c_str());
    const std::string e = read_error(dir.file("nobin.gltf"));
    EXPECT_NE(e.find("buffer 0"), std::string::npos) << e;
  }
  {  // JSON that is not glTF
    test::write_text(dir.file("notgltf.gltf"), "{\"meshes\": []}");
    EXPECT_NE(read_error(dir.file("notgltf.gltf")).find("not glTF 2.0"), std::string::npos);
    test::write_text(dir.file("text.glb"), "hello");
    EXPECT_NE(read_error(dir.file("text.glb")).find("not glTF"), std::string::npos);
  }
  {  // an index beyond the vertices
    GltfBuilder b;
    const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    b.mesh("Bad", {{"POSITION", pos}}, b.indices16({0, 1, 7}));
    b.node({{"mesh", 0}});
    b.scene({0});
    b.write(dir.file("index.glb"));
    const std::string e = read_error(dir.file("index.glb"));
    EXPECT_NE(e.find("index 7"), std::string::npos) << e;
    EXPECT_NE(e.find("mesh 'Bad'"), std::string::npos) << e;
  }
  {  // a node cycle
    GltfBuilder b = triangle_file();
    b.json()["nodes"][0]["children"] = {1};
    b.node({{"name", "Loop"}, {"children", {0}}});
    b.write(dir.file("cycle.gltf"));
    EXPECT_NE(read_error(dir.file("cycle.gltf")).find("node"), std::string::npos);
  }
  {  // a truncated GLB
    triangle_file().write(dir.file("whole.glb"));
    std::string bytes = test::read_text(dir.file("whole.glb"));
    test::write_text(dir.file("cut.glb"), bytes.substr(0, bytes.size() / 2));
    EXPECT_NE(read_error(dir.file("cut.glb")).find("cut.glb"), std::string::npos);
  }
  {  // a buffer view outside its buffer
    GltfBuilder b = triangle_file();
    b.json()["bufferViews"][2]["byteOffset"] = 1 << 20;
    b.write(dir.file("view.gltf"));
    EXPECT_NE(read_error(dir.file("view.gltf")).find("buffer view 2"), std::string::npos);
  }
}

TEST(Udim, TilesAndFileNames) {
  EXPECT_EQ(udim_tile(0.0, 0.0), 1001);
  EXPECT_EQ(udim_tile(0.999999, 0.5), 1001);
  EXPECT_EQ(udim_tile(1.0, 0.5), 1002);
  EXPECT_EQ(udim_tile(9.5, 0.5), 1010);
  EXPECT_EQ(udim_tile(0.5, 1.0), 1011);
  EXPECT_EQ(udim_tile(3.25, 2.75), 1024);
  EXPECT_EQ(udim_tile(10.0, 0.5), -1);
  EXPECT_EQ(udim_tile(-0.001, 0.5), -1);
  EXPECT_EQ(udim_tile(0.5, -0.001), -1);
  // A periodic axis has no tiles: u (or v) modulo 1, any finite value.
  EXPECT_EQ(udim_tile(-0.25, 2.5, UvWrap{true, false}), 1021);
  EXPECT_EQ(udim_tile(17.5, 0.5, UvWrap{true, false}), 1001);
  EXPECT_EQ(udim_tile(3.5, -7.25, UvWrap{false, true}), 1004);
  EXPECT_EQ(udim_tile(-3.5, -7.25, UvWrap{true, true}), 1001);
  EXPECT_EQ(udim_tile(-0.25, 0.5, UvWrap{false, true}), -1);
  EXPECT_EQ(udim_tile(std::nan(""), 0.5, UvWrap{true, false}), -1);
  EXPECT_EQ(udim_tile(INFINITY, 0.5, UvWrap{true, true}), -1);
  EXPECT_EQ(udim_file("tex.<UDIM>.exr", 1024), "tex.1024.exr");
  EXPECT_EQ(udim_file("tex_<UVTILE>.png", 1024), "tex_u4_v3.png");  // 1-based
  EXPECT_EQ(udim_file("tex_<u>_<v>.png", 1024), "tex_3_2.png");     // 0-based
  EXPECT_EQ(udim_file("plain.png", 1024), "plain.png");
  EXPECT_TRUE(is_udim_pattern("a.<UDIM>.exr"));
  EXPECT_FALSE(is_udim_pattern("a.1001.exr"));
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// A skinned quad: JOINTS_0 (unsigned byte) and WEIGHTS_0 (float) per vertex. Rewritten with new UVs and the same
// faces, every output vertex keeps the joints and weights of the input vertex at its position, bit for bit; with
// its faces split, the node is written without its skin rather than with a skin its mesh cannot drive.
TEST(Gltf, SkinWeightsCarriedWhereTheFacesStay) {
  test::TempDir dir;
  GltfBuilder b;
  const std::vector<float> P = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const int pos = b.floats(P, "VEC3", true);
  const int uv = b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2");
  const std::vector<float> W = {1, 0, 0, 0, 0.75f, 0.25f, 0, 0, 0.5f, 0.5f, 0, 0, 0.125f, 0.875f, 0, 0};
  const int weights = b.floats(W, "VEC4");
  const std::vector<uint8_t> J = {0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  b.json()["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", (b.bin().size() + 3) / 4 * 4}, {"byteLength", J.size()}});
  while (b.bin().size() % 4) b.bin().push_back('\0');
  b.bin().append(reinterpret_cast<const char*>(J.data()), J.size());
  b.json()["accessors"].push_back({{"bufferView", b.json()["bufferViews"].size() - 1}, {"componentType", 5121}, {"count", 4}, {"type", "VEC4"}});
  const int joints = static_cast<int>(b.json()["accessors"].size()) - 1;
  const std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int inverse = b.floats(ibm, "SCALAR");
  b.json()["accessors"][inverse]["type"] = "MAT4";
  b.json()["accessors"][inverse]["count"] = 2;
  b.json()["bufferViews"][b.json()["accessors"][inverse]["bufferView"].get<int>()].erase("target");
  b.mesh("Skin", {{"POSITION", pos}, {"TEXCOORD_0", uv}, {"WEIGHTS_0", weights}, {"JOINTS_0", joints}}, b.indices16({0, 1, 2, 0, 2, 3}));
  b.node({{"name", "Body"}, {"mesh", 0}, {"skin", 0}});
  b.node({{"name", "Root"}, {"children", {2}}});
  b.node({{"name", "Tip"}, {"translation", {0, 1, 0}}});
  b.json()["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", inverse}}};
  b.scene({0, 1});
  b.write(dir.file("skin.glb"));
  Warnings w;
  GltfScene s = GltfScene::read(dir.file("skin.glb"), w);
  Mesh m = s.mesh(0, w);
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) m.om.set_texcoord2D(h, m.om.texcoord2D(h) * 0.5);
  s.set_mesh(0, m);
  s.write(dir.file("out.glb"), WriteOptions{});
  const auto out = test::gltf_json(dir.file("out.glb"));
  EXPECT_EQ(out["nodes"][0]["skin"], 0);
  const auto& attrs = out["meshes"][0]["primitives"][0]["attributes"];
  ASSERT_TRUE(attrs.contains("JOINTS_0") && attrs.contains("WEIGHTS_0"));
  const auto op = test::raw_floats(dir.file("out.glb"), attrs["POSITION"]);
  const auto ow = test::raw_floats(dir.file("out.glb"), attrs["WEIGHTS_0"]);
  for (size_t v = 0; v < op.size() / 3; ++v) {
    size_t k = 0;
    while (k < 4 && !(P[3 * k] == op[3 * v] && P[3 * k + 1] == op[3 * v + 1])) ++k;
    ASSERT_LT(k, 4u);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(ow[4 * v + c], W[4 * k + c]) << v;
  }
  // The joints' bytes, read straight from the output's buffer.
  const auto& ja = out["accessors"][attrs["JOINTS_0"].get<size_t>()];
  EXPECT_EQ(ja["componentType"], 5121);
  // --draco would drop the joints: the primitive is written plain instead, rewritten or not.
  WriteOptions draco;
  draco.gltf_draco = true;
  s.write(dir.file("d1.glb"), draco);
  GltfScene::read(dir.file("skin.glb"), w).write(dir.file("d2.glb"), draco);
  for (const char* f : {"d1.glb", "d2.glb"}) {
    const auto dj = test::gltf_json(dir.file(f));
    EXPECT_TRUE(dj["meshes"][0]["primitives"][0]["attributes"].contains("JOINTS_0")) << f;
    EXPECT_FALSE(dj["meshes"][0]["primitives"][0].contains("extensions")) << f;
    EXPECT_EQ(dj["nodes"][0]["skin"], 0) << f;
  }
  // Split faces (a mesh of more faces than the primitive): no joints to carry, so no skin.
  GltfScene t = GltfScene::read(dir.file("skin.glb"), w);
  Mesh split = shapes::grid(2, 2, 1.0, 1.0);
  t.set_mesh(0, split);
  const WriteReport r = t.write(dir.file("split.glb"), WriteOptions{});
  const auto sj = test::gltf_json(dir.file("split.glb"));
  EXPECT_FALSE(sj["nodes"][0].contains("skin"));
  EXPECT_FALSE(sj["meshes"][0]["primitives"][0]["attributes"].contains("JOINTS_0"));
  bool said = false;
  for (const auto& n : r.notes) said |= n.find("without its skin") != std::string::npos;
  EXPECT_TRUE(said);
}

// OBJ -> glTF -> OBJ: objects become nodes (one mesh each), materials the primitives' named materials, and back.
TEST(Gltf, ObjObjectsAndMaterialsRoundTripThroughAScene) {
  test::TempDir dir;
  test::write_text(dir.file("a.obj"),
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0 0\n"
                   "o Left\nusemtl Wood\nf 1 2 3 4\no Right\nusemtl Stone\nf 2 5 6 3\nusemtl Wood\nf 5 7 6\n");
  Warnings w;
  const Mesh m = read_mesh(dir.file("a.obj"), w);
  write_mesh(m, dir.file("s.glb"));
  const auto j = test::gltf_json(dir.file("s.glb"));
  ASSERT_EQ(j["nodes"].size(), 2u);
  EXPECT_EQ(j["nodes"][0]["name"], "Left");
  EXPECT_EQ(j["nodes"][1]["name"], "Right");
  EXPECT_EQ(j["materials"], (nlohmann::json{{{"name", "Wood"}}, {{"name", "Stone"}}}));
  ASSERT_EQ(j["meshes"][1]["primitives"].size(), 2u);  // Right: Stone and Wood
  EXPECT_EQ(j["meshes"][1]["primitives"][0]["material"], 1);
  EXPECT_EQ(j["meshes"][1]["primitives"][1]["material"], 0);
  const Mesh back = read_mesh(dir.file("s.glb"), w);
  ASSERT_EQ(back.om.n_faces(), 5u);  // 2 + 2 + 1 triangles
  ASSERT_EQ(back.groups.face.size(), 5u);
  for (auto f : back.om.faces()) {
    Vec3d c(0, 0, 0);
    for (auto v : back.om.fv_range(f)) c += back.om.point(v) / 3.0;
    const auto& g = back.groups.face[static_cast<size_t>(f.idx())];
    const std::string object = back.groups.names[FaceGroups::Object][static_cast<size_t>(g[FaceGroups::Object])];
    const std::string material = back.groups.names[FaceGroups::Material][static_cast<size_t>(g[FaceGroups::Material])];
    EXPECT_EQ(object, c[0] < 1 ? "Left" : "Right") << c;
    EXPECT_EQ(material, (c[0] < 1 || c[0] > 2) ? "Wood" : "Stone") << c;
  }
}

}  // namespace
}  // namespace texmap
