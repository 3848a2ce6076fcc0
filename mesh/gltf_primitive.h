// glTF primitives to and from texmap's data, behind gltf_scene.h: a primitive's accessors (or its Draco bytes) as a
// soup, and the output document assembled from the input's JSON with the rewritten primitives' new accessors.
#pragma once

#include "formats.h"
#include "gltf_document.h"
#include "gltf_scene.h"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texmap::gltf {

// The primitive in its own space: glTF vertices with equal positions welded into one soup vertex, UVs (v flipped
// to texmap's convention) and normals per corner, COLOR_0 per vertex; strips and fans as triangles.
MeshSoup primitive_soup(const Document& d, const GltfPrimitive& g, Warnings& warnings);

// The glTF vertex of each corner (per halfedge; -1 for boundary halfedges) of `mesh`, built from the primitive and
// changed since only in its attributes (UVs, normals): {} when its faces are no longer the primitive's (split,
// dropped), or the primitive is Draco-compressed.
std::vector<int64_t> corner_sources(const Document& d, const GltfPrimitive& g, const Mesh& mesh);

// Appends `part` to `all` with positions through the column-major matrix `m`, normals through its inverse
// transpose, and the winding reversed where m mirrors (glTF's rule for a negative determinant). any_*: whether
// the whole has UVs, normals, colours (a part without them gets none per corner, white).
void append_transformed(MeshSoup& all, const MeshSoup& part, const std::array<double, 16>& m, bool any_uv,
                        bool any_normal, bool any_color);

struct Written {
  std::string json_text, bin;
};

// What a primitive is written from: a mesh (shared, not copied, between the primitives cut from it) and the faces
// of it the primitive holds (empty: all). No mesh: the primitive as the file has it.
struct Rewrite {
  std::shared_ptr<const Mesh> mesh;
  std::vector<int> faces;
  explicit operator bool() const { return mesh != nullptr; }
};
// The output: the input's JSON, the primitives with `rewrite[i]` written from that mesh (plain, or Draco with
// opt.gltf_draco), every accessor and buffer view still referenced copied into one buffer, image URIs made relative
// to `path`'s folder. Counts and notes go to `report`.
Written assemble(const Document& d, const std::vector<GltfPrimitive>& prims, const std::vector<Rewrite>& rewrite,
                 const std::string& path, const WriteOptions& opt, WriteReport& report);

}  // namespace texmap::gltf
