// Baking from a detailed mesh (high) onto a simple mesh's UVs (low): for every texel of the low mesh's UV layout, the
// point and interpolated normal of the low surface give a ray from the cage (the low surface pushed out along its
// normal by the cage offset) inward; its first hit on the high mesh within max_front in front of the low surface and
// max_rear behind it is the texel's sample. Maps: height (signed distance along the low normal, object units),
// normal of the high mesh at the hit (object space, or in the low mesh's tangent frames: the frames texmap bump bakes
// and decodes with, see mapping/bump/normal_map.h), position of the hit, ambient occlusion over the hit's hemisphere,
// and the high mesh's vertex colour. Texels with no hit keep a neutral value and are counted.
#pragma once

#include "mapping/texture/image.h"
#include "mapping/texture/texture.h"
#include "mesh/mesh.h"
#include "mesh/udim.h"

#include <functional>
#include <map>
#include <string>

namespace texmap {

enum BakeMap : unsigned { BakeHeight = 1, BakeNormal = 2, BakePosition = 4, BakeAO = 8, BakeColor = 16 };

struct BakeOptions {
  int width = 1024, height = 1024;
  unsigned maps = BakeHeight | BakeNormal;
  double max_front = 0, max_rear = 0;  // 0: from the bounding boxes (printed in the report)
  double cage_offset = -1;             // < 0: max_front (the ray starts at the front limit)
  const Mesh* cage = nullptr;          // rays from the corresponding point of this mesh (the low mesh's topology) instead
  const Texture* high_map = nullptr;   // color: the high mesh's texture at the hit's UV (else its vertex colours)
  Filter high_map_filter = Filter::EWA;  // over the footprint of one low texel mapped onto the high mesh's UVs
  int samples = 1;                     // N x N rays per texel, averaged
  int gutter = 4;                      // texels of dilation around every chart
  UvWrap wrap;                         // periodic UVs: triangles across the map's edge bake on both sides, the gutter wraps
  int ao_rays = 64;
  double ao_distance = 0;              // 0: a tenth of the high mesh's bounding-box diagonal
  unsigned seed = 1;
  bool tangent_space = false;          // normal map in the low mesh's tangent frames (else object space)
  bool green_up = true;                // tangent space: OpenGL (+Y up); false: DirectX
  std::function<void(size_t done, size_t total)> progress;  // rows done (may be empty)
};

struct BakeReport {
  size_t texels_covered = 0;  // texel samples inside some low triangle
  size_t hits = 0, misses = 0;
  size_t texels_dilated = 0;  // filled by the gutter
  size_t uv_outside = 0;      // low triangles reaching out of their UDIM tile (baked clipped to it), or in none
                              // (along a wrapped axis: only those spanning more than 5 periods, baked at 5)
  std::vector<int> tiles;     // the UDIM tiles baked (1001 + u_tile + 10 v_tile)
  size_t mirrored_faces = 0;  // low triangles whose UV orientation is reversed (baked per face all the same)
  size_t overlapping_texels = 0;  // texels inside two low triangles' UVs (the later triangle's sample is kept)
  size_t overlapping_faces = 0;   // low triangles with such texels
  double max_front = 0, max_rear = 0, cage_offset = 0, ao_distance = 0;
  double height_min = 0, height_max = 0;
};

// The images bake_maps names follow udim_tiles(low, opt.wrap) (mesh/udim.h), so a caller can check every output path
// before baking.


// Throws MeshError naming low.source when the low mesh has no UVs, UsageError for bad options. Returns one image per
// map asked for ("height" 1 channel, "normal" 3 (n * 0.5 + 0.5), "position" 3, "ao" 1, "color" 4), named "MAP" when
// the UVs stay in the first tile (0..1), else "MAP.TILE" for every UDIM tile the low mesh's UVs reach.
std::map<std::string, Image> bake_maps(const Mesh& low, const Mesh& high, const BakeOptions& opt, BakeReport& report);

}  // namespace texmap
