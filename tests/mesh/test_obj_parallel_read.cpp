// The parallel OBJ parser against the serial one, element for element: random files of positions, texture
// coordinates, normals and faces in every index form (negative indices reaching across chunk ends, faces between
// vertices, polygons, comments, blank lines, tabs, CRLF), at chunk sizes from one byte to the whole file; refused
// (the serial reader's turn) for everything it does not read and for every error, the serial message unchanged.
#include "mesh/formats.h"
#include "mesh/mesh_io.h"
#include "mesh/obj_parallel_read.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

std::string random_obj(std::mt19937& rng, bool uv, bool normals, bool mixed_forms) {
  std::string t = "# a comment\n\n";
  std::uniform_real_distribution<double> x(-10, 10);
  std::uniform_int_distribution<int> pick(0, 99);
  size_t nv = 0, nvt = 0, nvn = 0;
  auto num = [&](double d) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", d);
    return std::string(b);
  };
  for (int step = 0; step < 400; ++step) {
    const int r = pick(rng);
    const char* sp = r % 7 == 0 ? "\t" : " ";
    const char* eol = r % 11 == 0 ? "\r\n" : r % 13 == 0 ? "  \n" : "\n";
    if (r < 35 || nv < 3) {
      t += std::string(r % 5 == 0 ? "  " : "") + "v" + sp + num(x(rng)) + " " + num(x(rng)) + sp + num(x(rng)) + eol;
      ++nv;
    } else if (r < 45 && uv) {
      t += "vt " + num(x(rng)) + " " + num(x(rng)) + eol, ++nvt;
    } else if (r < 55 && normals) {
      t += "vn " + num(x(rng)) + " " + num(x(rng)) + " " + num(x(rng)) + eol, ++nvn;
    } else if (r < 58) {
      t += r % 2 ? "# comment f 1 2 3\n" : "\n";
    } else {
      const int corners = 3 + pick(rng) % 4;
      t += "f";
      for (int k = 0; k < corners; ++k) {
        // Positive, or negative (relative to what is defined so far).
        auto index = [&](size_t pool) {
          const long long i = static_cast<long long>(pick(rng) % pool);
          return pick(rng) % 3 == 0 ? std::to_string(-(i + 1)) : std::to_string(i + 1);
        };
        std::string c = index(nv);
        const int form = mixed_forms ? pick(rng) % 4 : 3;
        const bool with_uv = uv && nvt > 0 && (form == 1 || form == 3), with_n = normals && nvn > 0 && (form >= 2);
        if (with_uv || with_n) {
          c += "/";
          if (with_uv) c += index(nvt);
          if (with_n) c += "/" + index(nvn);
        }
        t += sp + c;
      }
      t += eol;
    }
  }
  return t;
}

void expect_same(const MeshSoup& a, const MeshSoup& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]) << i;
  EXPECT_EQ(a.uv_pool, b.uv_pool);
  EXPECT_EQ(a.normal_pool, b.normal_pool);
  EXPECT_EQ(a.face_offsets, b.face_offsets);
  EXPECT_EQ(a.corner_vertex, b.corner_vertex);
  EXPECT_EQ(a.corner_uv, b.corner_uv);
  EXPECT_EQ(a.corner_normal, b.corner_normal);
  EXPECT_EQ(a.index_base, b.index_base);
  EXPECT_TRUE(a.colors.empty() && b.colors.empty());
}

TEST(ObjParallelRead, SameSoupAsTheSerialReaderAtEveryChunkSize) {
  test::TempDir d;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const bool uv = trial % 3 != 0, normals = trial % 2 == 0, mixed = trial % 4 != 1;
    const std::string text = random_obj(rng, uv, normals, mixed);
    const std::string path = d.file("t" + std::to_string(trial) + ".obj");
    test::write_text(path, text);
    ASSERT_LT(text.size(), kObjParallelMinBytes);  // so read_obj_soup reads it serially: the reference
    Warnings w;
    const MeshSoup serial = read_obj_soup(path, w);
    EXPECT_TRUE(w.items.empty());
    for (size_t chunk : {size_t(1), size_t(3), size_t(17), size_t(256), size_t(4096), text.size()}) {
      MeshSoup par;
      ASSERT_TRUE(parse_obj_geometry_parallel(text, chunk, par)) << "trial " << trial << " chunk " << chunk;
      SCOPED_TRACE("trial " + std::to_string(trial) + " chunk " + std::to_string(chunk));
      expect_same(serial, par);
    }
  }
}

// Face lines short enough for the count's bit masks (64 bytes from the line's keyword on, and 64 bytes of text after
// it: a long comment follows each here) count the corners and see UV and normal indices as the byte loop does: the
// same soup as the serial reader's, and the same refusals. Lengths 63 to 65 bytes sit at the masks' edge.
TEST(ObjParallelRead, FaceLinesCountTheSameByMasksAsByteByByte) {
  test::TempDir d;
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n";
  const std::string pad = "# " + std::string(80, 'x') + "\n";
  auto spaced = [](size_t length) {  // "f 1/1/1 <spaces> 2/2/1 3/1/1": `length` bytes after the "f"
    return "f 1/1/1" + std::string(length - 18, ' ') + " 2/2/1 3/1/1";
  };
  int n = 0;
  for (const std::string& face : {std::string("f 1 2 3"), std::string("f\t1\t2 \t3\r"), std::string("f 1/1 2/2 3/1  "),
                                  std::string("f 1//1 2//1 3//1"), std::string("f 1/1/1 2/2/1 3/1/1"),
                                  std::string("f -3/-2/-1 -2/-1/-1 -1/-2/-1"), std::string("f 1 2/2 3"), std::string("f 1 2//1 3"),
                                  std::string("f 1 2 3 1/1/1 2/2/1"), spaced(63), spaced(64), spaced(65)}) {
    const std::string text = head + face + "\n" + pad + face + "\n" + pad;
    const std::string path = d.file("m" + std::to_string(n++) + ".obj");
    test::write_text(path, text);
    Warnings w;
    const MeshSoup serial = read_obj_soup(path, w);
    for (size_t chunk : {size_t(1), size_t(40), text.size()}) {
      MeshSoup par;
      const bool ok = parse_obj_geometry_parallel(text, chunk, par);
      ASSERT_TRUE(ok) << face << " chunk " << chunk;
      SCOPED_TRACE(face + " chunk " + std::to_string(chunk));
      expect_same(serial, par);
    }
  }
  for (const std::string& face : {std::string("f 1/1  2/ 1 3"), std::string("f 1 2/ 1 3")}) {
    MeshSoup par;
    EXPECT_FALSE(parse_obj_geometry_parallel(head + face + "\n" + pad, 1000, par)) << face;
  }
}

TEST(ObjParallelRead, LeavesToTheSerialReaderWhatItDoesNotRead) {
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
  using namespace std::string_literals;
  for (const std::string& tail : std::vector<std::string>{"o thing\nf 1 2 3\n", "g part\nf 1 2 3\n", "usemtl red\nf 1 2 3\n", "s 1\nf 1 2 3\n",
                                 "mtllib a.mtl\n", "t crease 2/1/0 0 1 2\n", "l 1 2\n", "p 1\n", "vp 0.5\n",
                                 "v 1 1 1 0.5 0.5 0.5\n", "v 1 1 1 2\n", "curv 0 1 1 2\n",
                                 // errors: the serial reader words them, with their lines
                                 "f 0 1 2\n", "f -4 1 2\n", "f 1/x 2 3\n", "f 1/-2 2 3\n", "v 1 2\n", "vt\n", "vn 1 2\n",
                                 "f 1 2 3junk\n",
                                 // one corner to the reader, two runs of characters: "2/ 2" is vertex 2 with UV 2
                                 "f 1/1  2/ 1 3\n",
                                 // ... and in a file whose corners have no other UV index (no array of them is made)
                                 "f 1 2/ 1 3\n",
                                 // not text: a NUL byte, in a comment or in a number
                                 "# a\0b\nf 1 2 3\n"s, "v 0 0\0 1\nf 1 2 3\n"s}) {
    for (size_t chunk : {size_t(1), size_t(8), size_t(1000)}) {
      MeshSoup out;
      out.file = "keep";
      EXPECT_FALSE(parse_obj_geometry_parallel(head + tail, chunk, out)) << tail;
      EXPECT_EQ(out.file, "keep");
      EXPECT_TRUE(out.positions.empty());
    }
  }
}

TEST(ObjParallelRead, ALargeFileReadsInParallelAndItsErrorsStillNameTheLine) {
  test::TempDir d;
  // A grid of (n+1)^2 vertices and 2 n^2 triangles, over the parallel threshold.
  const int n = 300;
  std::string t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) t += "v " + std::to_string(i * 0.001) + " " + std::to_string(j * 0.001) + " 0.25\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, e = c + 1;
      t += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(e) + "\nf " + std::to_string(a) + " " +
           std::to_string(e) + " " + std::to_string(c) + "\n";
    }
  ASSERT_GT(t.size(), kObjParallelMinBytes);
  test::write_text(d.file("big.obj"), t);
  Warnings w;
  const Mesh m = read_mesh(d.file("big.obj"), w);
  EXPECT_EQ(m.om.n_vertices(), size_t((n + 1) * (n + 1)));
  EXPECT_EQ(m.om.n_faces(), size_t(2 * n * n));
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(n + 2)), Vec3d(0.001, 0.001, 0.25));
  // The same file with one bad index near its end: the serial reader's message, with the line.
  const long lines = static_cast<long>(std::count(t.begin(), t.end(), '\n'));
  test::write_text(d.file("bad.obj"), t + "f 1 2 -999999999\n");
  try {
    read_mesh(d.file("bad.obj"), w);
    FAIL() << "accepted an index out of range";
  } catch (const MeshError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.obj"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::to_string(lines + 1)), std::string::npos) << msg;
    EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  }
}

TEST(ObjParallelRead, ALargeFileWithANulByteIsNotText) {
  // The NUL check runs inside the parallel parse's chunks; a NUL in any chunk (first byte, a comment mid-file, last
  // byte) is still
  // the serial reader's error, naming the file, and no mesh.
  test::TempDir d;
  std::string t;
  while (t.size() <= kObjParallelMinBytes) t += "v 0.125 0.25 0.5\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n# a comment\n";
  const size_t comment = t.find("# a comment", t.size() / 2) + 2;  // (a NUL there the parser would skip otherwise)
  for (const size_t at : {size_t(0), comment, t.size() - 1}) {
    std::string bad = t;
    bad[at] = '\0';
    test::write_text(d.file("nul.obj"), bad);
    Warnings w;
    try {
      read_mesh(d.file("nul.obj"), w);
      FAIL() << "read a file with a NUL byte at " << at;
    } catch (const MeshError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("nul.obj"), std::string::npos) << msg;
      EXPECT_NE(msg.find("NUL bytes"), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace texmap
