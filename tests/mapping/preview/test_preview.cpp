// Pictures: a plane seen head-on with a checker shows the expected colours at known pixels; a cube's hidden faces
// do not show; the UV layout fills the expected pixels and paints a flipped face red.
#include "mapping/preview/render_view.h"
#include "mapping/preview/uv_layout.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

Vec3d px(const Image& img, int x, int y) { return Vec3d(img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)); }

TEST(Preview, PlaneHeadOnShowsCheckerQuadrants) {
  // The unit square in z = 0 with UV = (x, y), seen from +z: the camera's up is +y, so up in the picture is +v.
  Mesh g = shapes::grid(4, 4);
  RenderOptions o;
  o.width = o.height = 101;
  o.views = {Vec3d(0, 0, 1)};
  o.checker_cells = 2;  // four quadrants: (u<1/2, v<1/2) and (u>1/2, v>1/2) light, the others dark
  const Image img = render_views(g, o);
  ASSERT_EQ(img.width, 101);
  ASSERT_EQ(img.height, 101);
  const int c = 50;
  const double light = px(img, c + 10, c + 10)[0], dark = px(img, c - 10, c + 10)[0];
  EXPECT_GT(light, 0.8);  // 0.93 x (0.22 + 0.78 |n.l|), n.l close to 1
  EXPECT_LT(dark, 0.35);
  EXPECT_NEAR(px(img, c - 10, c - 10)[0], light, 0.02);  // lower-left: u, v < 1/2, light
  EXPECT_NEAR(px(img, c + 10, c - 10)[0], dark, 0.02);   // lower-right: dark
  // The dark colour is blue-ish (0.22, 0.30, 0.45 before shading): blue > red.
  EXPECT_GT(px(img, c - 10, c + 10)[2], px(img, c - 10, c + 10)[0]);
  // The corners of the picture are background (the framing leaves a margin around the bounding sphere): all four
  // alike, and neither checker colour.
  for (const auto& [x, y] : {std::pair{100, 0}, std::pair{0, 100}, std::pair{100, 100}})
    EXPECT_LT((px(img, x, y) - px(img, 0, 0)).norm(), 1e-6);
  EXPECT_GT((px(img, 0, 0) - px(img, c + 10, c + 10)).norm(), 0.3);
  EXPECT_GT((px(img, 0, 0) - px(img, c - 10, c + 10)).norm(), 0.05);
}

TEST(Preview, HiddenFacesOfACubeDoNotShow) {
  // The sample cube's cross atlas: every side has its own cell, so a texture with one colour per cell tells which
  // side is seen. Looking along -x (camera on +x), only the +x side (cell 2,1) may appear.
  Mesh m = shapes::cube(0.5);
  Image t;
  t.width = 4, t.height = 3, t.channels = 3;
  t.texels.assign(4 * 3 * 3, 0.f);
  auto cell = [&](int cu, int cv, Vec3d c) {
    for (int k = 0; k < 3; ++k) t.at(cu, cv, k) = static_cast<float>(c[k]);
  };
  cell(2, 1, Vec3d(0, 1, 0));  // +x: green
  cell(0, 1, Vec3d(1, 0, 0));  // -x: red
  cell(1, 0, Vec3d(0, 0, 1));  // -z
  cell(1, 2, Vec3d(1, 1, 0));  // +z
  cell(1, 1, Vec3d(1, 0, 1));  // -y
  cell(3, 1, Vec3d(0, 1, 1));  // +y
  const Texture tex(t, {Wrap::Clamp, Wrap::Clamp});
  RenderOptions o;
  o.width = o.height = 64;
  o.views = {Vec3d(1, 0, 0)};
  o.texture = &tex;
  o.filter = Filter::Nearest;
  o.supersample = 1;
  const Image img = render_views(m, o);
  int green = 0, other = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const Vec3d c = px(img, x, y);
      if (c[1] > 0.3 && c[0] < 0.05 && c[2] < 0.05) ++green;
      else if (c[0] > 0.3 || c[2] > 0.3) ++other;  // any other side's colour
    }
  EXPECT_GT(green, 400);
  EXPECT_EQ(other, 0);
}

TEST(Preview, UVLayoutFillsTheFacesAndPaintsFlippedRed) {
  // One quad covering [0, 1/2]^2 in UV, and one flipped triangle in the upper-right quadrant.
  Mesh m;
  m.attrs.corner_uvs = true;
  request_attributes(m);
  auto& om = m.om;
  auto a = om.add_vertex(Vec3d(0, 0, 0)), b = om.add_vertex(Vec3d(1, 0, 0)), c = om.add_vertex(Vec3d(1, 1, 0)),
       d = om.add_vertex(Vec3d(0, 1, 0));
  auto f = om.add_face(std::vector<OpenMesh::VertexHandle>{a, b, c, d});
  for (auto h : om.fh_range(f)) om.set_texcoord2D(h, om.point(om.to_vertex_handle(h))[0] * Vec2d(0.5, 0) + om.point(om.to_vertex_handle(h))[1] * Vec2d(0, 0.5));
  auto e = om.add_vertex(Vec3d(2, 0, 0)), g = om.add_vertex(Vec3d(2, 1, 0));
  auto f2 = om.add_face(std::vector<OpenMesh::VertexHandle>{b, e, g});
  for (auto h : om.fh_range(f2)) {
    const auto v = om.to_vertex_handle(h);
    // Mirrored in u: the triangle's UV winding is opposite to its 3-D winding.
    om.set_texcoord2D(h, v == b ? Vec2d(0.9, 0.6) : v == e ? Vec2d(0.6, 0.6) : Vec2d(0.6, 0.9));
  }
  UVLayoutOptions o;
  o.size = 200;
  const Image img = render_uv_layout(m, o);
  EXPECT_EQ(img.width, 350);
  EXPECT_EQ(img.height, 200);
  // Inside the quad (not on an edge): the quad maps its square onto [0, 1/2]^2 uniformly, an isometry up to scale,
  // so it has the colour of a square mapped isometrically (stretch is measured relative to the mesh's overall
  // scale), and not that of a square stretched 4:1.
  auto layout_of = [](double su, double sv) {  // a unit square whose UV is (su x, sv y)
    Mesh q;
    q.attrs.corner_uvs = true;
    request_attributes(q);
    std::vector<OpenMesh::VertexHandle> vs;
    for (const Vec3d& p : {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(1, 1, 0), Vec3d(0, 1, 0)}) vs.push_back(q.om.add_vertex(p));
    const auto face = q.om.add_face(vs);
    for (auto h : q.om.fh_range(face)) {
      const Vec3d p = q.om.point(q.om.to_vertex_handle(h));
      q.om.set_texcoord2D(h, Vec2d(su * p[0], sv * p[1]));
    }
    UVLayoutOptions lo;
    lo.size = 200;
    return render_uv_layout(q, lo);
  };
  const Vec3d q = px(img, 50, 50), iso = px(layout_of(0.9, 0.9), 50, 50);
  EXPECT_LT((q - iso).norm(), 1e-6);
  // A second mesh: a square stretched 4:1 beside an isometric one, so its stretch relative to the whole is not 1.
  {
    Mesh two;
    two.attrs.corner_uvs = true;
    request_attributes(two);
    auto& t = two.om;
    std::vector<OpenMesh::VertexHandle> a1, a2;
    for (const Vec3d& p : {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(1, 1, 0), Vec3d(0, 1, 0)}) a1.push_back(t.add_vertex(p));
    for (const Vec3d& p : {Vec3d(2, 0, 0), Vec3d(3, 0, 0), Vec3d(3, 1, 0), Vec3d(2, 1, 0)}) a2.push_back(t.add_vertex(p));
    const auto g1 = t.add_face(a1), g2 = t.add_face(a2);
    for (auto h : t.fh_range(g1)) {
      const Vec3d p = t.point(t.to_vertex_handle(h));
      t.set_texcoord2D(h, Vec2d(0.4 * p[0], 0.3 + 0.4 * p[1]));
    }
    for (auto h : t.fh_range(g2)) {  // 1 x 1 in 3-D onto 0.4 x 0.1 in UV: stretched 4:1 relative to the first
      const Vec3d p = t.point(t.to_vertex_handle(h));
      t.set_texcoord2D(h, Vec2d(0.5 + 0.4 * (p[0] - 2), 0.45 + 0.1 * p[1]));
    }
    UVLayoutOptions lo;
    lo.size = 200;
    const Image both = render_uv_layout(two, lo);
    EXPECT_GT((px(both, 140, 100) - px(both, 40, 100)).norm(), 0.1);  // the stretched square against the isometric one
  }
  // Outside every face: the background, lighter than any face's fill.
  const Vec3d bg = px(img, 150, 40);
  EXPECT_GT(bg[0] + bg[1] + bg[2], q[0] + q[1] + q[2] + 0.5);
  // Inside the flipped triangle: red (red well above green and blue), unlike the quad's fill.
  const Vec3d r = px(img, 130, 130);
  EXPECT_GT(r[0], 0.6);
  EXPECT_LT(r[1], 0.5 * r[0]);
  EXPECT_LT(r[2], 0.5 * r[0]);
  EXPECT_GT((r - q).norm(), 0.3);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// A unit quad in z = 0 with red vertex colours and vertex normals `n`, seen from straight above.
Mesh red_quad(const Vec3d& n) {
  Mesh m = shapes::grid(1, 1);
  m.attrs.vertex_colors = true;
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_color(v, Vec4uc(255, 0, 0, 255)), m.om.set_normal(v, n.normalized());
  return m;
}

Vec3d centre_pixel(const Mesh& m, bool colors, bool normals) {
  RenderOptions o;
  o.width = o.height = 64;
  o.views = {Vec3d(0, 0, 1)};
  o.supersample = 1;
  o.vertex_colors = colors;
  o.mesh_normals = normals;
  const Image img = render_views(m, o);
  return Vec3d(img.at(32, 32, 0), img.at(32, 32, 1), img.at(32, 32, 2));
}

TEST(Preview, DrawsVertexColoursAndShadesWithTheMeshNormals) {
  const Mesh flat = red_quad(Vec3d(0, 0, 1));
  const Vec3d grey = centre_pixel(flat, false, false);
  EXPECT_NEAR(grey[0], grey[1], 1e-6);  // checker or grey: no red cast
  const Vec3d red = centre_pixel(flat, true, false);
  EXPECT_GT(red[0], 0.3);
  EXPECT_NEAR(red[1], 0.0, 1e-6);
  EXPECT_NEAR(red[2], 0.0, 1e-6);
  // Normals equal to the face's normal shade as the flat face does; tilted ones (as a bump makes) shade differently.
  EXPECT_NEAR(centre_pixel(flat, true, true)[0], red[0], 1e-6);
  const Vec3d tilted = centre_pixel(red_quad(Vec3d(1, 0, 1)), true, true);
  EXPECT_GT(std::abs(tilted[0] - red[0]), 0.02);
}

}  // namespace
}  // namespace texmap
