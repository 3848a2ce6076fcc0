// glTF scenes through the command line: a scene of three meshes under transformed nodes with two materials (written
// by the test from closed forms) through project, bump and convert; each mesh in its own space; --mesh leaves the
// others' bytes alone; paths a scene brings (its .bin) checked; malformed scenes refused with the file named.
#include "tests/support/gltf_builder.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace texmap {
namespace {

using test::GltfBuilder;

constexpr int kSegments = 16, kRings = 8;

// A unit lat-long sphere about +Z (poles single vertices), a cube [-1,1]^3 with flat faces, a quad; nodes: Ball
// (translated, scaled 2) with child Box, and Floor; materials Stone (ball) and Wood (box, floor).
GltfBuilder three_meshes() {
  GltfBuilder b;
  std::vector<float> sp = {0, 0, 1};
  std::vector<uint32_t> si;
  for (int r = 1; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const double th = M_PI * r / kRings, ph = 2 * M_PI * s / kSegments;
      sp.push_back(float(std::sin(th) * std::cos(ph)));
      sp.push_back(float(std::sin(th) * std::sin(ph)));
      sp.push_back(float(std::cos(th)));
    }
  for (float c : {0.f, 0.f, -1.f}) sp.push_back(c);
  const uint32_t south = static_cast<uint32_t>(sp.size() / 3 - 1);
  auto ring = [](int r, int s) { return static_cast<uint32_t>(1 + (r - 1) * kSegments + (s % kSegments)); };
  for (int s = 0; s < kSegments; ++s) si.insert(si.end(), {0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < kRings; ++r)
    for (int s = 0; s < kSegments; ++s)
      si.insert(si.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
  for (int s = 0; s < kSegments; ++s) si.insert(si.end(), {ring(kRings - 1, s), south, ring(kRings - 1, s + 1)});
  const int stone = b.material("Stone"), wood = b.material("Wood");
  b.mesh("Sphere", {{"POSITION", b.floats(sp, "VEC3", true)}}, b.indices32(si), stone);
  const std::vector<float> cube = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
  b.mesh("Cube", {{"POSITION", b.floats(cube, "VEC3", true)}},
         b.indices16({0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7}), wood);
  b.mesh("Plane", {{"POSITION", b.floats({-2, 0, -2, 2, 0, -2, 2, 0, 2, -2, 0, 2}, "VEC3", true)},
                   {"TEXCOORD_0", b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2")}},
         b.indices16({0, 2, 1, 0, 3, 2}), wood);
  b.node({{"name", "Ball"}, {"mesh", 0}, {"translation", {10, 0, 0}}, {"scale", {2, 2, 2}}, {"children", {1}}});
  b.node({{"name", "Box"}, {"mesh", 1}, {"translation", {0, 3, 0}}, {"extras", {{"id", 42}}}});
  b.node({{"name", "Floor"}, {"mesh", 2}, {"translation", {0, -1, 0}}});
  b.scene({0, 2});
  return b;
}

int attribute(const nlohmann::json& j, int mesh, const char* name) {
  return j["meshes"][mesh]["primitives"][0]["attributes"][name].get<int>();
}

TEST(CliGltf, ProjectEachMeshInItsOwnSpaceKeepingTheScene) {
  test::TempDir d;
  three_meshes().write(d.file("scene.glb"));
  auto r = test::run(TEXMAP_BINARY, "project " + d.file("scene.glb") + " -o " + d.file("out.gltf") +
                                        " --onto sphere --axis 0,0,1 --ref 1,0,0 --report " + d.file("r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = nlohmann::json::parse(test::read_text(d.file("r.json")));
  ASSERT_EQ(rep["meshes"].size(), 3u);
  EXPECT_EQ(rep["meshes"][0]["mesh"], "mesh 'Sphere' primitive 0");
  EXPECT_EQ(rep["meshes"][0]["nodes"], (nlohmann::json{"Ball"}));
  EXPECT_EQ(rep["meshes"][0]["material"], "Stone");
  EXPECT_EQ(rep["meshes"][1]["material"], "Wood");
  // The ball is fitted in its own space (radius 1, centre at its origin), not in the world (radius 2 at x = 10).
  const auto& surf = rep["meshes"][0]["projection"]["surface"];
  EXPECT_NEAR(surf["radius"].get<double>(), 1.0, 1e-6);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(surf["center"][k].get<double>(), 0.0, 1e-6);
  const auto in = test::gltf_json(d.file("scene.glb")), out = test::gltf_json(d.file("out.gltf"));
  EXPECT_EQ(out["nodes"], in["nodes"]);
  EXPECT_EQ(out["materials"], in["materials"]);
  EXPECT_EQ(out["scenes"], in["scenes"]);
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(out["meshes"][m]["name"], in["meshes"][m]["name"]);
    EXPECT_EQ(out["meshes"][m]["primitives"][0]["material"], in["meshes"][m]["primitives"][0]["material"]);
  }
  // The ball's UVs against the closed form of its (object-space) positions: u = atan2(y, x) / 2pi, v = 1 - acos(z)/pi
  // in texmap's convention, so glTF's v = acos(z) / pi. Vertices on the seam and the poles are skipped.
  const auto pos = test::raw_floats(d.file("out.gltf"), attribute(out, 0, "POSITION"));
  const auto uv = test::raw_floats(d.file("out.gltf"), attribute(out, 0, "TEXCOORD_0"));
  ASSERT_EQ(pos.size() / 3, uv.size() / 2);
  size_t checked = 0;
  for (size_t i = 0; i < uv.size() / 2; ++i) {
    const double x = pos[3 * i], y = pos[3 * i + 1], z = pos[3 * i + 2];
    if (std::hypot(x, y) < 1e-6) continue;
    double u = std::atan2(y, x) / (2 * M_PI);
    if (u < 0) u += 1;
    if (u < 1e-6 || u > 1 - 1e-6) continue;
    EXPECT_NEAR(uv[2 * i], u, 2e-6) << i;
    EXPECT_NEAR(uv[2 * i + 1], std::acos(std::clamp(z / std::sqrt(x * x + y * y + z * z), -1.0, 1.0)) / M_PI, 2e-6) << i;
    ++checked;
  }
  EXPECT_GT(checked, 90u);
}

TEST(CliGltf, MeshSelectionLeavesTheOthersBitForBit) {
  test::TempDir d;
  three_meshes().write(d.file("scene.gltf"));
  auto r = test::run(TEXMAP_BINARY, "project " + d.file("scene.gltf") + " -o " + d.file("out.glb") + " --onto box --mesh Box --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = nlohmann::json::parse(r.out);
  ASSERT_EQ(rep["meshes"].size(), 1u);
  EXPECT_EQ(rep["meshes"][0]["nodes"], (nlohmann::json{"Box"}));
  EXPECT_EQ(rep["meshes_kept"], 2);
  const auto in = test::gltf_json(d.file("scene.gltf")), out = test::gltf_json(d.file("out.glb"));
  for (int m : {0, 2}) {
    for (const char* a : {"POSITION", "TEXCOORD_0"}) {
      if (!in["meshes"][m]["primitives"][0]["attributes"].contains(a)) continue;
      const auto x = test::raw_floats(d.file("scene.gltf"), attribute(in, m, a));
      const auto y = test::raw_floats(d.file("out.glb"), attribute(out, m, a));
      ASSERT_EQ(x.size(), y.size());
      EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * 4), 0) << m << " " << a;
    }
  }
  EXPECT_TRUE(out["meshes"][1]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  // A name no mesh or node has: a usage error listing the names there are, nothing written.
  r = test::run(TEXMAP_BINARY, "project " + d.file("scene.gltf") + " -o " + d.file("none.glb") + " --onto box --mesh Nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'Ball'"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("none.glb")));
}

TEST(CliGltf, BumpEveryMeshOfTheScene) {
  test::TempDir d;
  three_meshes().write(d.file("scene.glb"));
  // A ramp height map (16 x 16 PGM: heights 0..255 along x).
  std::string pgm = "P5 16 16 255\n";
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) pgm.push_back(static_cast<char>(x * 17));
  test::write_text(d.file("h.pgm"), pgm);
  auto r = test::run(TEXMAP_BINARY, "bump " + d.file("scene.glb") + " -o " + d.file("b.glb") + " --map " + d.file("h.pgm") +
                                        " --scale 0.05 --onto box --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = nlohmann::json::parse(r.out);
  ASSERT_EQ(rep["meshes"].size(), 3u);
  const size_t triangles[3] = {2 * kSegments + 2 * kSegments * (kRings - 2), 12, 2};
  for (int m = 0; m < 3; ++m) EXPECT_EQ(rep["meshes"][m]["bump"]["corners"], 3 * triangles[m]) << m;
  const auto out = test::gltf_json(d.file("b.glb"));
  for (int m = 0; m < 3; ++m) {
    const auto n = test::raw_floats(d.file("b.glb"), attribute(out, m, "NORMAL"));
    ASSERT_FALSE(n.empty());
    for (size_t i = 0; i < n.size(); i += 3) EXPECT_NEAR(std::sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]), 1.0, 1e-6);
  }
  // --normal-map writes one map: with three meshes it is refused before anything is written.
  r = test::run(TEXMAP_BINARY, "bump " + d.file("scene.glb") + " -o " + d.file("c.glb") + " --map " + d.file("h.pgm") +
                                   " --onto box --normal-map " + d.file("n.png"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("c.glb")));
}

TEST(CliGltf, DisplaceEveryMeshInItsOwnSpace) {
  test::TempDir d;
  three_meshes().write(d.file("scene.glb"));
  // A constant map of 1 (scale 0.1, midlevel 0): every point moves 0.1 along its normal, in the mesh's own units.
  std::string pgm = "P5 4 4 255\n" + std::string(16, static_cast<char>(255));
  test::write_text(d.file("one.pgm"), pgm);
  auto r = test::run(TEXMAP_BINARY, "displace " + d.file("scene.glb") + " -o " + d.file("d.glb") + " --map " + d.file("one.pgm") +
                                        " --scale 0.1 --uniform 0 --mesh Ball --onto sphere --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = nlohmann::json::parse(r.out);
  ASSERT_EQ(rep["meshes"].size(), 1u);
  const auto out = test::gltf_json(d.file("d.glb"));
  const auto pos = test::raw_floats(d.file("d.glb"), attribute(out, 0, "POSITION"));
  ASSERT_FALSE(pos.empty());
  // --uniform 0: no new vertices. The ball's vertices were on its unit sphere with the sphere's normals (the mesh's
  // normals are computed from its faces, close to radial), so each lands near radius 1 + 0.1: its node's scale 2 is
  // not applied (object space).
  for (size_t i = 0; i < pos.size(); i += 3)
    EXPECT_NEAR(std::sqrt(pos[i] * pos[i] + pos[i + 1] * pos[i + 1] + pos[i + 2] * pos[i + 2]), 1.1, 2e-3) << i / 3;
  EXPECT_EQ(out["nodes"], test::gltf_json(d.file("scene.glb"))["nodes"]);
}

TEST(CliGltf, ConvertKeepsTheSceneAndDracoRoundTrips) {
  test::TempDir d;
  three_meshes().write(d.file("scene.gltf"));
  auto r = test::run(TEXMAP_BINARY, "convert " + d.file("scene.gltf") + " " + d.file("c.glb") + " --draco --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = test::gltf_json(d.file("c.glb"));
  for (int m = 0; m < 3; ++m) EXPECT_TRUE(c["meshes"][m]["primitives"][0]["extensions"].contains("KHR_draco_mesh_compression"));
  r = test::run(TEXMAP_BINARY, "convert " + d.file("c.glb") + " " + d.file("back.gltf"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto back = test::gltf_json(d.file("back.gltf")), in = test::gltf_json(d.file("scene.gltf"));
  EXPECT_EQ(back["nodes"], in["nodes"]);
  EXPECT_FALSE(back.contains("extensionsUsed"));
  // info lists the scene.
  r = test::run(TEXMAP_BINARY, "info " + d.file("c.glb") + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["scene"]["primitives"].size(), 3u);
  EXPECT_EQ(info["scene"]["materials"], (nlohmann::json{"Stone", "Wood"}));
  EXPECT_EQ(info["scene"]["roots"], (nlohmann::json{0, 2}));
  EXPECT_TRUE(info["scene"]["primitives"][0]["draco"].get<bool>());
  // A scene read as one mesh (to OBJ): every instance in world space. The ball (radius 1, scale 2, at x = 10).
  r = test::run(TEXMAP_BINARY, "info " + d.file("scene.gltf") + " --json -");
  const auto world = nlohmann::json::parse(r.out);
  EXPECT_NEAR(world["bbox"]["max"][0].get<double>(), 12.0, 1e-6);
}

TEST(CliGltf, PathsTheSceneBringsAreChecked) {
  test::TempDir d;
  GltfBuilder b = three_meshes();
  b.write(d.file("a.gltf"));
  // The output is the input (and its .bin the input's buffer): refused without --in-place.
  auto r = test::run(TEXMAP_BINARY, "convert " + d.file("a.gltf") + " " + d.file("a.gltf"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = test::run(TEXMAP_BINARY, "project " + d.file("a.gltf") + " -o " + d.file("a.gltf") + " --onto box --in-place");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::gltf_json(d.file("a.gltf"))["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  // An output whose .bin is a buffer another input reads: refused, naming it.
  GltfBuilder other = three_meshes();
  other.write(d.file("other.gltf"));
  nlohmann::json j = test::gltf_json(d.file("other.gltf"));
  j["buffers"][0]["uri"] = "out.bin";  // other.gltf reads out.bin
  std::rename(d.file("other.bin").c_str(), d.file("out.bin").c_str());
  test::write_text(d.file("other.gltf"), j.dump());
  r = test::run(TEXMAP_BINARY, "convert " + d.file("other.gltf") + " " + d.file("out.gltf"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("out.bin"), std::string::npos) << r.err;
  // Malformed: exit 1 naming the file.
  test::write_text(d.file("bad.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 3}}]}]}");
  r = test::run(TEXMAP_BINARY, "project " + d.file("bad.gltf") + " -o " + d.file("bad_out.glb") + " --onto box");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.gltf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("accessors"), std::string::npos) << r.err;
}

// An OBJ from 3ds Max names its material in Latin-1 ("Terraind\xE6k" in assimp's regr01.obj): glTF's JSON must be
// UTF-8, so the name is written as U+00E6 and the report says so; the file parses with a strict JSON parser. A
// report naming an input path that is not UTF-8 is written (its byte as U+FFFD) and the command succeeds.
// glTF to glTF keeps a primitive's accessors as they were, but only after checking them: a scene whose second mesh
// indexes a vertex it does not have (as assimp's IndexOutOfRange.gltf) is refused naming that primitive, and nothing
// is written, whether the output is plain or Draco.
TEST(CliGltf, ConvertRefusesAPrimitiveItWouldCopyWithIndicesOutOfRange) {
  test::TempDir d;
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  b.mesh("Good", {{"POSITION", pos}}, b.indices16({0, 1, 2}));
  b.mesh("Broken", {{"POSITION", pos}}, b.indices16({0, 1, 255}));
  b.node({{"name", "G"}, {"mesh", 0}});
  b.node({{"name", "B"}, {"mesh", 1}});
  b.scene({0, 1});
  b.write(d.file("in.gltf"));
  for (const char* extra : {"", " --draco"}) {
    auto r = test::run(TEXMAP_BINARY, "convert " + d.file("in.gltf") + " " + d.file("out.glb") + extra);
    EXPECT_EQ(r.exit_code, 1) << extra << r.err;
    EXPECT_NE(r.err.find("'Broken'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("index 255"), std::string::npos) << r.err;
    EXPECT_FALSE(test::file_exists(d.file("out.glb"))) << extra;
  }
}

// A .gltf's image embedded as a data URI moves into the GLB's binary chunk as a buffer view with its media type (the
// Khronos validator warns of DATA_URI_GLB otherwise; seen on assimp's BoxTextured-glTF-Embedded): the same bytes.
TEST(CliGltf, AnEmbeddedImageMovesIntoTheGlbBinaryChunk) {
  test::TempDir d;
  GltfBuilder b;
  b.mesh("Tri", {{"POSITION", b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true)}, {"TEXCOORD_0", b.floats({0, 0, 1, 0, 0, 1}, "VEC2")}},
         b.indices16({0, 1, 2}), b.material("Painted"));
  b.json()["images"] = {{{"uri", "data:image/png;base64,iVBORw0KGgogdGV4bWFwIGltYWdlIGJ5dGVz"}}};
  b.json()["textures"] = {{{"source", 0}}};
  b.json()["materials"][0]["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", 0}}}};
  b.node({{"name", "T"}, {"mesh", 0}});
  b.scene({0});
  b.write(d.file("in.gltf"));
  auto r = test::run(TEXMAP_BINARY, "convert " + d.file("in.gltf") + " " + d.file("out.glb"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = test::gltf_json(d.file("out.glb"));
  const auto& im = j["images"][0];
  EXPECT_FALSE(im.contains("uri")) << im;
  EXPECT_EQ(im["mimeType"], "image/png");
  ASSERT_TRUE(im.contains("bufferView")) << im;
  EXPECT_EQ(test::raw_view(d.file("out.glb"), im["bufferView"].get<int>()), std::string("\x89PNG\r\n\x1a\n texmap image bytes"));
  // Written as .gltf again, the image keeps its place: the buffer view, which a .gltf may hold too.
  r = test::run(TEXMAP_BINARY, "convert " + d.file("out.glb") + " " + d.file("again.gltf"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j2 = test::gltf_json(d.file("again.gltf"));
  EXPECT_EQ(test::raw_view(d.file("again.gltf"), j2["images"][0]["bufferView"].get<int>()), std::string("\x89PNG\r\n\x1a\n texmap image bytes"));
}

TEST(CliGltf, NamesThatAreNotUtf8AreWrittenAsLatin1AndReportsStillWritten) {
  test::TempDir d;
  test::write_text(d.file("deck.obj"), "o Terraind\xE6k-01\nusemtl Terraind\xE6k\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const char* out : {"deck.gltf", "deck.glb"}) {
    auto r = test::run(TEXMAP_BINARY, "convert " + d.file("deck.obj") + " " + d.file(out) + " --report -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rep = nlohmann::json::parse(r.out);
    EXPECT_NE(rep.dump().find("not UTF-8"), std::string::npos) << r.out;
    if (std::string(out) == "deck.gltf") {
      const auto j = nlohmann::json::parse(test::read_text(d.file(out)));  // throws on invalid UTF-8
      EXPECT_EQ(j["materials"][0]["name"], "Terraind\xC3\xA6k");
      EXPECT_EQ(j["nodes"][0]["name"], "Terraind\xC3\xA6k-01");
    }
  }
  const std::string latin1_path = d.file("k\xE6" "de.obj");
  test::write_text(latin1_path, test::read_text(d.file("deck.obj")));
  auto r = test::run(TEXMAP_BINARY, "project '" + latin1_path + "' -o " + d.file("p.obj") + " --onto plane --report " + d.file("r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(d.file("r.json")));
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_NE(j["input"].get<std::string>().find("k\xEF\xBF\xBD" "de.obj"), std::string::npos) << j["input"];
}

}  // namespace
}  // namespace texmap
