#include "solid_texture.h"

#include "mesh/diagnostics.h"

#include <algorithm>
#include <cmath>

namespace texmap {

NoiseKind noise_from_string(const std::string& s) {
  if (s == "perlin") return NoiseKind::Perlin;
  if (s == "fbm") return NoiseKind::FBm;
  if (s == "turbulence") return NoiseKind::Turbulence;
  throw UsageError("unknown noise '" + s + "' (perlin, fbm, turbulence)");
}
const char* to_string(NoiseKind k) {
  switch (k) {
    case NoiseKind::Perlin: return "perlin";
    case NoiseKind::FBm: return "fbm";
    case NoiseKind::Turbulence: return "turbulence";
  }
  return "?";
}

SolidTexture::SolidTexture(const SolidOptions& o) : opt_(o), noise_(o.seed) {
  if (!(o.params.frequency > 0) || !(o.params.lacunarity > 1) || o.params.octaves < 1 || o.params.octaves > 32 || !(o.params.gain > 0))
    throw UsageError("noise needs " + field("NoiseParams::frequency") + " > 0, " + field("NoiseParams::lacunarity") + " > 1, 1 <= " + field("NoiseParams::octaves") + " <= 32 and " + field("NoiseParams::gain") + " > 0");
  if (opt_.kind == NoiseKind::Perlin) opt_.params.octaves = 1;
  double s = 0, a = 1;
  for (int i = 0; i < opt_.params.octaves; ++i, a *= opt_.params.gain) s += a;
  amplitude_sum_ = s;
  texture_scale_ = std::max({std::abs(o.scale[0]), std::abs(o.scale[1]), std::abs(o.scale[2])});
  if (!(texture_scale_ > 0)) throw UsageError(field("SolidOptions::frame") + ": the scale must not be zero");
}

double SolidTexture::value(const Vec3d& p, double h) const {
  const Vec3d w((p[0] - opt_.offset[0]) * opt_.scale[0], (p[1] - opt_.offset[1]) * opt_.scale[1], (p[2] - opt_.offset[2]) * opt_.scale[2]);
  const double ht = opt_.band_limit ? h * texture_scale_ : 0;
  if (opt_.volume) return opt_.volume->sample(w, ht);
  if (opt_.kind == NoiseKind::Turbulence) return turbulence(noise_, w, opt_.params, ht) / amplitude_sum_;
  return fbm(noise_, w, opt_.params, ht) / amplitude_sum_;
}

SolidColorReport bake_solid_color(Mesh& mesh, const SolidTexture& tex) {
  PolyMesh& om = mesh.om;
  mesh.attrs.vertex_colors = true;
  request_attributes(mesh);
  SolidColorReport r;
  double oct = 0;
  for (auto v : om.vertices()) {
    double len = 0;
    int n = 0;
    for (auto h : om.voh_range(v)) len += om.calc_edge_length(h), ++n;
    const double h = n ? len / n : 0;
    const double x = tex.value(om.point(v), h);
    const double g = (tex.options().volume || tex.options().kind == NoiseKind::Turbulence) ? x : 0.5 + 0.5 * x;
    const unsigned char c = static_cast<unsigned char>(std::lround(std::clamp(g, 0.0, 1.0) * 255));
    om.set_color(v, Vec4uc(c, c, c, 255));
    oct += octaves_allowed(tex.options().params, tex.options().band_limit ? h * std::max({std::abs(tex.options().scale[0]), std::abs(tex.options().scale[1]), std::abs(tex.options().scale[2])}) : 0);
    ++r.vertices;
  }
  r.mean_octaves = r.vertices ? oct / r.vertices : 0;
  return r;
}

}  // namespace texmap
