#include "cube_map.h"

#include "mesh/diagnostics.h"

#include <cmath>

namespace texmap {

CubeFaceCoord cube_face_coord(const Vec3d& d) {
  const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
  double sc, tc, ma;
  CubeFaceCoord c;
  if (ax >= ay && ax >= az) {
    ma = ax;
    if (d[0] >= 0) c.face = 0, sc = -d[2], tc = -d[1];
    else c.face = 1, sc = d[2], tc = -d[1];
  } else if (ay >= az) {
    ma = ay;
    if (d[1] >= 0) c.face = 2, sc = d[0], tc = d[2];
    else c.face = 3, sc = d[0], tc = -d[2];
  } else {
    ma = az;
    if (d[2] >= 0) c.face = 4, sc = d[0], tc = -d[1];
    else c.face = 5, sc = -d[0], tc = -d[1];
  }
  if (!(ma > 0)) return CubeFaceCoord{};
  c.s = 0.5 * (sc / ma + 1);
  c.t = 0.5 * (tc / ma + 1);
  return c;
}

Vec3d cube_face_dir(const CubeFaceCoord& c) {
  const double sc = 2 * c.s - 1, tc = 2 * c.t - 1;
  Vec3d d;
  switch (c.face) {
    case 0: d = Vec3d(1, -tc, -sc); break;
    case 1: d = Vec3d(-1, -tc, sc); break;
    case 2: d = Vec3d(sc, 1, tc); break;
    case 3: d = Vec3d(sc, -1, -tc); break;
    case 4: d = Vec3d(sc, -tc, 1); break;
    default: d = Vec3d(-sc, -tc, -1); break;
  }
  return d.normalized();
}

CubeLayout detect_cube_layout(int w, int h, const std::string& file) {
  if (w * 3 == h * 4) return CubeLayout::CrossH;
  if (w * 4 == h * 3) return CubeLayout::CrossV;
  if (w == h * 6) return CubeLayout::Strip;
  throw MeshError(file, "cannot tell the cube-map layout from " + std::to_string(w) + " x " + std::to_string(h) +
                            " (4:3 cross-h, 3:4 cross-v, 6:1 strip, or 2:1 latlong); give " + field("EnvLayout"));
}
const char* to_string(CubeLayout l) {
  switch (l) {
    case CubeLayout::CrossH: return "cross-h";
    case CubeLayout::CrossV: return "cross-v";
    case CubeLayout::Strip: return "strip";
  }
  return "?";
}

CubeMap::CubeMap(const Image& img, CubeLayout layout) {
  int n = 0;
  int cells[6][2];
  bool rotated[6] = {false, false, false, false, false, false};
  switch (layout) {
    case CubeLayout::CrossH: {
      n = img.width / 4;
      const int c[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
      std::copy(&c[0][0], &c[0][0] + 12, &cells[0][0]);
      break;
    }
    case CubeLayout::CrossV: {
      n = img.width / 3;
      const int c[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3}};
      std::copy(&c[0][0], &c[0][0] + 12, &cells[0][0]);
      rotated[5] = true;
      break;
    }
    case CubeLayout::Strip: {
      n = img.height;
      for (int k = 0; k < 6; ++k) cells[k][0] = k, cells[k][1] = 0;
      break;
    }
  }
  if (n < 1) throw UsageError("cube map too small");
  for (int f = 0; f < 6; ++f) {
    Image face;
    face.width = face.height = n, face.channels = img.channels;
    face.texels.resize(static_cast<size_t>(n) * n * img.channels);
    for (int j = 0; j < n; ++j)      // j: face row from the top (the GL table's t)
      for (int i = 0; i < n; ++i) {  // i: face column (s)
        int si = i, sj = j;
        if (rotated[f]) si = n - 1 - i, sj = n - 1 - j;
        const int x = cells[f][0] * n + si;
        const int ytop = cells[f][1] * n + sj;  // from the top of the whole image
        const int y = img.height - 1 - ytop;    // Image rows count from the bottom
        for (int c = 0; c < img.channels; ++c) face.at(i, n - 1 - j, c) = img.at(x, y, c);  // face v = 1 - t
      }
    faces_[f] = std::make_unique<Texture>(std::move(face), WrapMode{Wrap::Clamp, Wrap::Clamp});
  }
}

void CubeMap::lookup(const Vec3d& d, double cone, Filter f, float* out) const {
  const int ch = channels();
  const double len = d.norm();
  if (!(len > 0)) {
    for (int c = 0; c < ch; ++c) out[c] = 0;
    return;
  }
  const Vec3d w = d / len;
  auto one = [&](const Vec3d& dir, double angle, float* o) {
    const CubeFaceCoord fc = cube_face_coord(dir);
    // d(s)/d(angle) is 1/2 at a face's centre and smaller towards its edges (cos^2 of the angle from the centre).
    const Vec3d u = dir.normalized();
    const double major = std::max({std::abs(u[0]), std::abs(u[1]), std::abs(u[2])});
    const double fp = 0.5 * angle * major * major;
    faces_[fc.face]->lookup(f, fc.s, 1 - fc.t, Footprint{fp, 0, 0, fp}, o);
  };
  if (!(cone > 0)) return one(w, 0, out);
  // Directions over the cone: the centre and a ring of 8, Gaussian weights, each filtered over a third of the cone.
  const Vec3d a = (std::abs(w[0]) < 0.9 ? cross(w, Vec3d(1, 0, 0)) : cross(w, Vec3d(0, 1, 0))).normalized();
  const Vec3d b = cross(w, a);
  const double step = std::tan(std::min(cone, 2.5) / 3);
  double acc[4] = {0, 0, 0, 0}, wsum = 0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      const double wt = std::exp(-0.5 * (i * i + j * j));
      float o[4];
      one(w + step * (i * a + j * b), cone / 3, o);
      for (int c = 0; c < ch; ++c) acc[c] += wt * o[c];
      wsum += wt;
    }
  for (int c = 0; c < ch; ++c) out[c] = static_cast<float>(acc[c] / wsum);
}

}  // namespace texmap
