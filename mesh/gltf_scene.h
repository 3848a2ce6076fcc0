// glTF 2.0 scenes (.gltf with its buffers and images beside it, or .glb): several meshes under a node hierarchy,
// materials and texture references, Draco-compressed primitives (KHR_draco_mesh_compression) or plain accessors.
//
// A scene is read whole and written back with every JSON member it had (nodes, transforms, materials, textures,
// extensions, extras, animations): only the primitives a command replaced (set_mesh) get new accessors; the others
// keep their values bit for bit. texmap's v runs up from the bottom of a map, glTF's down from the top:
// v = 1 - v_gltf on read and on write, in double (exact for every float UV down to 2^-29).
#pragma once

#include "diagnostics.h"
#include "formats.h"
#include "mesh.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace texmap {

// One triangle primitive of one glTF mesh, as a command sees it.
struct GltfPrimitive {
  int mesh = -1, primitive = -1;              // indices in the file
  std::string mesh_name;                      // the glTF mesh's name ("" if it has none)
  int material = -1;                          // index, -1 for none
  std::string material_name;
  std::vector<std::string> nodes;             // the nodes that instance the mesh (their names, or "node N")
  std::vector<std::array<double, 16>> world;  // each instance's local-to-world matrix, column-major as glTF has it
  std::vector<std::string> attributes;        // the file's attribute semantics (POSITION, NORMAL, TEXCOORD_0, ...)
  size_t vertices = 0, triangles = 0;
  bool draco = false;                         // stored with KHR_draco_mesh_compression
  std::string label() const;                  // "mesh 'Cube' primitive 0" (or "mesh 2 primitive 0")
  bool named(const std::string& name) const;  // its mesh's name, or the name of a node instancing it
};

struct GltfNode {
  std::string name;
  int mesh = -1;
  std::vector<int> children;
  bool has_matrix = false;  // a matrix, or translation/rotation/scale
};

struct GltfSceneSummary {
  std::vector<GltfNode> nodes;
  std::vector<int> roots;  // of the default scene
  std::vector<std::string> materials, images, extensions_used;
  size_t meshes = 0, skipped_primitives = 0;  // skipped: points and lines (kept in the file, not modelled)
};

class GltfScene {
 public:
  GltfScene();
  ~GltfScene();
  GltfScene(GltfScene&&) noexcept;
  GltfScene& operator=(GltfScene&&) noexcept;

  // Throws MeshError naming the file and the element (accessor, buffer view, node...) for anything malformed.
  static GltfScene read(const std::string& path, Warnings& warnings);
  // A scene of one node holding `mesh` (named `name`), for writing a single mesh as glTF.
  static GltfScene single(const Mesh& mesh, const std::string& name);
  // The same without a copy: the scene refers to `mesh`, which must outlive it.
  static GltfScene single(std::shared_ptr<const Mesh> mesh, const std::string& name);

  const std::vector<GltfPrimitive>& primitives() const;
  GltfSceneSummary summary() const;
  // The primitive as a texmap mesh in its own (object) space: vertices welded where positions are equal (glTF
  // splits them at UV and normal seams), UVs and normals per corner, COLOR_0 per vertex.
  Mesh mesh(size_t i, Warnings& warnings) const;
  // Every instance of every primitive in world space (node transforms applied), as one soup.
  MeshSoup world_soup(Warnings& warnings) const;
  // The primitive is written from `mesh` (new accessors); its attributes texmap does not model (TANGENT, further
  // TEXCOORD_n and COLOR_n, JOINTS, WEIGHTS, morph targets) are dropped and said in the write report's notes.
  void set_mesh(size_t i, const Mesh& mesh);

  // Writes .glb (one binary chunk) or .gltf (+ STEM.bin beside it; see gltf_buffer_path); image URIs are rewritten
  // relative to the output's folder. opt.gltf_draco compresses every primitive.
  WriteReport write(const std::string& path, const WriteOptions& opt) const;

 private:
  static GltfScene read_checked(const std::string& path, Warnings& warnings);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

bool is_gltf_path(const std::string& path);        // .gltf or .glb (case-insensitive)
std::string gltf_buffer_path(const std::string& path);  // the .bin a .gltf output writes ("" for .glb)
std::vector<std::string> gltf_resources(const std::string& path);  // files a glTF refers to (buffers, images)

}  // namespace texmap
