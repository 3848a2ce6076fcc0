#include "patch_distance.h"

#include <algorithm>

namespace texmap::test {

double facet_distance(const PatchSet& surface, const PatchTessellation& t, const PatchAtlas& atlas) {
  const PolyMesh& om = t.mesh.om;
  double worst = 0;
  for (auto f : om.faces()) {
    const int bf = t.base_face[f.idx()];
    const AtlasTile& T = atlas.tiles[bf];
    Vec3d P[4];
    Vec2d st[4];
    int n = 0;
    for (auto h : om.fh_range(f)) {
      if (n == 4) return -1;  // not a triangle or quad
      P[n] = om.point(om.to_vertex_handle(h));
      const Vec2d uv = om.texcoord2D(h);
      st[n++] = Vec2d((uv[0] - T.u0) / (T.u1 - T.u0), (uv[1] - T.v0) / (T.v1 - T.v0));
    }
    auto check = [&](const double* w) {
      Vec3d Q(0, 0, 0);
      Vec2d q(0, 0);
      for (int c = 0; c < n; ++c) Q += w[c] * P[c], q += w[c] * st[c];
      const double x[2] = {q[0], q[1]};
      LimitSample s;
      surface.evaluate(bf, x, s);
      worst = std::max(worst, (s.P - Q).norm());
    };
    if (n == 3) {
      for (int a = 0; a <= 3; ++a)
        for (int b = 0; a + b <= 3; ++b) {
          const double w[3] = {1 - a / 3.0 - b / 3.0, a / 3.0, b / 3.0};
          check(w);
        }
    } else {
      for (int i = 0; i <= 2; ++i)
        for (int j = 0; j <= 2; ++j) {
          const double x = i / 2.0, y = j / 2.0;
          const double w[4] = {(1 - x) * (1 - y), x * (1 - y), x * y, (1 - x) * y};
          check(w);
        }
    }
  }
  return worst;
}

}  // namespace texmap::test
