// The project's mesh type: an OpenMesh polygon mesh in double precision with texture coordinates on corners.
//
// A corner is a (face, vertex) pair; OpenMesh stores it on the halfedge of the face that points *to* the vertex,
// so two faces that share a vertex but not a UV (a seam) keep both values exactly.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

// OpenMesh's property vectors of the types below are compiled once, in openmesh_properties.cpp, not in every file
// that touches a mesh: their push_back copies a default-constructed VectorT (left uninitialized by OpenMesh's
// design), which GCC 12 reports as maybe-uninitialized wherever it is instantiated. That one file silences it.
extern template class OpenMesh::PropertyT<OpenMesh::Vec3d>;
extern template class OpenMesh::PropertyT<OpenMesh::Vec2d>;
extern template class OpenMesh::PropertyT<OpenMesh::Vec4uc>;

#include <array>
#include <cstddef>
#include <cstdint>

#include <string>
#include <utility>
#include <vector>

namespace texmap {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
  using Color = OpenMesh::Vec4uc;  // RGBA, 8 bits each; alpha = 255 when the input had none
};

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using Vec2d = OpenMesh::Vec2d;
using Vec3d = OpenMesh::Vec3d;
using Vec4uc = OpenMesh::Vec4uc;

// Which attributes the input carried (and so which ones a writer must keep or refuse to drop).
struct AttributeSet {
  bool corner_uvs = false;      // halfedge texcoords 2D
  bool vertex_normals = false;  // one normal per vertex
  bool corner_normals = false;  // halfedge normals (normals that differ per corner)
  bool vertex_colors = false;   // per-vertex RGB(A)
  bool color_alpha = false;     // the colours had an alpha channel
  bool corner_derivatives = false;  // Du, Dv per corner (patch tessellations): written where the format allows
};

// Subdivision sharpness the input carried (OBJ `t crease 2/1/0 a b s` and `t corner 1/1/0 v s` tags, OpenSubdiv's
// shape format; 0-based vertex indices), used by `texmap patch` and written back to OBJ.
struct SharpnessTags {
  std::vector<std::pair<int, int>> crease_edges;
  std::vector<double> crease_sharpness;
  std::vector<int> corner_vertices;
  std::vector<double> corner_sharpness;
  // OpenSubdiv's shape-format options (regression/common/far_utils.h); -1 = not given (the command's option applies).
  int vtx_boundary = -1;      // t interpolateboundary 1/0/0 N: 0 none, 1 edge-and-corner, 2 edge-only
  int fvar_boundary = -1;     // t facevaryinginterpolateboundary 1/0/0 N: 0..5 = FVAR_LINEAR_NONE, CORNERS_ONLY,
                              //   CORNERS_PLUS1, CORNERS_PLUS2, BOUNDARIES, ALL
  int crease_method = -1;     // t creasemethod 0/0/1 normal|chaikin: 0 normal (uniform), 1 chaikin
  int smooth_triangles = -1;  // t smoothtriangles 0/0/1 catmark|smooth: 0 catmark, 1 smooth
  std::vector<int> hole_faces;  // t hole N/0/0 f...: faces (0-based) that are holes
  bool empty() const {
    return crease_edges.empty() && corner_vertices.empty() && vtx_boundary < 0 && fvar_boundary < 0 && crease_method < 0 &&
           smooth_triangles < 0 && hole_faces.empty();
  }
};

// OBJ's grouping statements: which object (`o`), group (`g`), material (`usemtl`) and smoothing group (`s`) each
// face is in, and the material libraries (`mtllib`) the file names. Read and written by OBJ; every operation that
// splits faces gives each piece its face's entry.
struct FaceGroups {
  enum Kind { Object = 0, Group = 1, Material = 2, Smoothing = 3 };
  std::vector<std::string> names[4];       // the distinct arguments of each statement, as written ("wood", "1", "off")
  std::vector<std::string> mtllibs;        // mtllib arguments, as written (relative to the file)
  std::string mtllib_dir;                  // the folder they are relative to (the file's), for writing elsewhere
  std::vector<std::array<int, 4>> face;    // per face: an index into names[kind] per kind, -1 for none; empty: none
  bool empty() const { return face.empty() && mtllibs.empty(); }
  // The entries of `from` for faces taken from it: to.face[i] = from.face[origin[i]].
  static FaceGroups carried(const FaceGroups& from, const std::vector<uint32_t>& origin);
};

// An empty OpenMesh mesh without the per-element properties OpenMesh adds for its traits' item data (AttribKernelT's
// data_vpph_ and the halfedge, edge and face ones; its own comment: "FIXME: data properties might actually cost
// storage even if there are no data traits??"). They do: a byte per vertex, halfedge, edge and face, zero-filled
// wherever the mesh grows (12 MB touched and 20 MB reserved on 2M triangles), and MeshTraits has no item data; only
// OpenMesh's adaptive Composite subdivider reads them (mesh.data(), with traits of its own), which texmap does not use.
PolyMesh lean_polymesh();

struct Mesh {
  PolyMesh om = lean_polymesh();  // the geometry and attributes (properties requested as `attrs` says)
  AttributeSet attrs;    // what is present
  std::string source;    // file it was read from, for messages ("" if built in memory)
  // Per halfedge (corner), when attrs.corner_derivatives: the derivatives Du, Dv of the patch the corner lies on,
  // with respect to its parameters (s, t). Any change of topology must clear them.
  std::vector<Vec3d> corner_du, corner_dv;
  SharpnessTags sharpness;
  FaceGroups groups;     // OBJ objects, groups, materials, smoothing groups per face
  // When reading gave faces their own copies of vertices (non-manifold edges or vertices; a face repeating a vertex,
  // when asked for): per vertex, the file's vertex it copies (the file's vertices keep their indices, copies follow).
  // Empty when every vertex is the file's own. Only the reader sets it; anything that changes topology drops it.
  std::vector<int> source_vertex;
  size_t file_vertices() const {  // how many vertices the file has (the originals, before any copies)
    if (source_vertex.empty()) return om.n_vertices();
    size_t n = 0;
    while (n < source_vertex.size() && source_vertex[n] == static_cast<int>(n)) ++n;
    return n;
  }
};

// Room reserved (never touched) past a large mesh's vertex count, and edges and faces in proportion, where its arrays
// are made: the projection splits the few faces around its axis at their poles (two in every closed scan), and the
// arrays then grow in place instead of by a copy (OpenMesh's push_back doubles a full vector: 24 MB of points and
// 96 MB of halfedges copied on 2M triangles).
constexpr size_t kRoomVertices = 16;

// Requests the halfedge texcoords (idempotent). On a large mesh their array is made with room for the projection's
// splits (kRoomVertices), in whole huge pages (whole_huge_pages.h), and left untouched: whoever fills it touches it.
void request_corner_uvs(PolyMesh& om);

// Requests the OpenMesh properties that `attrs` names (idempotent).
void request_attributes(Mesh& mesh);

}  // namespace texmap
