// What a mesh file holds as read, before build_mesh's repair: counts, isolated vertices, edges shared by more than
// two faces (or twice in one direction), vertices whose faces do not form one fan, duplicate faces. `texmap info`
// reports these beside the repaired mesh, so it describes the file and what the repair would change.
#pragma once

#include "mesh_soup.h"

namespace texmap {

struct FileFacts {
  size_t vertices = 0, faces = 0, corners = 0;
  size_t isolated_vertices = 0;      // used by no face of the file
  size_t nonmanifold_edges = 0;      // edges with more than two faces, or two faces of the same direction
  size_t nonmanifold_vertices = 0;   // vertices whose faces form more than one fan (bowtie), or lie on such an edge
  size_t duplicate_faces = 0;        // faces with the same vertex set as an earlier face
  size_t faces_with_repeats = 0;     // faces that repeat a vertex (consecutively or not)
};

// Linear in the file's size (sorting aside). Indices out of range are skipped (build_mesh reports them).
FileFacts file_facts(const MeshSoup& s);

}  // namespace texmap
