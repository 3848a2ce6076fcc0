// Cube maps, which OpenImageIO's environment lookup does not do. Faces are chosen by the major axis with the (s, t)
// of the OpenGL cube-map table (s to the right, t down within each face image):
//   +X: s = -z, t = -y   -X: s = +z, t = -y   +Y: s = +x, t = +z   -Y: s = +x, t = -z   +Z: s = +x, t = -y
//   -Z: s = -x, t = -y   (each divided by |major|, then mapped from [-1, 1] to [0, 1])
// Layouts (face cells, each square):
//   cross-h (4 x 3):  row 0: . +Y . .   row 1: -X +Z +X -Z   row 2: . -Y . .
//   cross-v (3 x 4):  row 0: . +Y .     row 1: -X +Z +X      row 2: . -Y .      row 3: . -Z .  (-Z turned 180 degrees)
//   strip   (6 x 1):  +X -X +Y -Y +Z -Z (OpenEXR's order)
// Filtering is a direct convolution in direction space: a 3 x 3 pattern of directions over the footprint's cone, each
// filtered on its own face (clamped to the face, so texels come from the neighbouring face, never from the empty part
// of a cross), weighted by a Gaussian.
#pragma once

#include "mapping/texture/texture.h"
#include "mesh/mesh.h"

#include <array>
#include <memory>
#include <string>

namespace texmap {

enum class CubeLayout { CrossH, CrossV, Strip };

struct CubeFaceCoord {
  int face = 0;  // 0..5 = +X -X +Y -Y +Z -Z
  double s = 0.5, t = 0.5;
};

CubeFaceCoord cube_face_coord(const Vec3d& d);
Vec3d cube_face_dir(const CubeFaceCoord& c);  // unit direction

// The layout from the image's aspect ratio (4:3, 3:4, 6:1); throws MeshError naming the file otherwise.
CubeLayout detect_cube_layout(int width, int height, const std::string& file);
const char* to_string(CubeLayout l);

class CubeMap {
 public:
  CubeMap(const Image& img, CubeLayout layout);
  int channels() const { return faces_[0]->channels(); }
  int face_size() const { return faces_[0]->width(); }
  // The environment in direction d (any length) filtered over a cone of full angle `cone` (radians).
  void lookup(const Vec3d& d, double cone, Filter f, float* out) const;
  const Texture& face(int i) const { return *faces_[i]; }

 private:
  std::array<std::unique_ptr<Texture>, 6> faces_;
};

}  // namespace texmap
