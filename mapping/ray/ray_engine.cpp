#include "ray_engine.h"

#include "mesh/diagnostics.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace texmap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The line o + t d (d unit) against triangle (a, b, c) in double: t and the barycentric coordinates (b1, b2) of the
// point. Moller-Trumbore where the line crosses the plane; a line lying in the plane (to rounding: a grazing ray
// along a face) is clipped against the three edges instead (Cyrus-Beck), and its entry point taken. Returns false
// when the line misses (barycentrics outside by more than `tol`).
bool line_triangle(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c, double tol, double& t,
                   double& b1, double& b2) {
  const Vec3d e1 = b - a, e2 = c - a;
  const Vec3d n = cross(e1, e2);
  const double nn = n.norm();
  if (!(nn > 0)) return false;  // degenerate: no surface to hit
  const Vec3d pv = cross(d, e2);
  const double det = dot(e1, pv);
  const double scale = std::max({e1.norm(), e2.norm(), (o - a).norm()});
  if (std::abs(det) > 1e-12 * nn) {
    const double inv = 1 / det;
    const Vec3d tv = o - a;
    b1 = dot(tv, pv) * inv;
    const Vec3d qv = cross(tv, e1);
    b2 = dot(d, qv) * inv;
    t = dot(e2, qv) * inv;
    return std::isfinite(t) && b1 >= -tol && b2 >= -tol && b1 + b2 <= 1 + tol;
  }
  // In the plane?
  if (std::abs(dot(o - a, n)) > 1e-12 * nn * scale) return false;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  const Vec3d P[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Vec3d& p = P[i];
    const Vec3d& q = P[(i + 1) % 3];
    const Vec3d inward = cross(n, q - p);  // points into the triangle for a counter-clockwise (about n) edge
    const double num = dot(o - p, inward), den = dot(d, inward);
    if (std::abs(den) <= 1e-300) {
      if (num < -tol * inward.norm() * scale) return false;
      continue;
    }
    const double tt = -num / den;
    if (den > 0) t0 = std::max(t0, tt);
    else t1 = std::min(t1, tt);
  }
  if (!(t0 <= t1 + tol * scale) || !std::isfinite(t0)) return false;
  t = t0;
  const Vec3d x = o + t * d - a;
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det2 = g11 * g22 - g12 * g12;
  b1 = (g22 * dot(x, e1) - g12 * dot(x, e2)) / det2;
  b2 = (g11 * dot(x, e2) - g12 * dot(x, e1)) / det2;
  return true;
}

// The closest point of segment [a, b] to p.
Vec3d closest_on_segment(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  const Vec3d ab = b - a;
  const double l2 = ab.sqrnorm();
  if (!(l2 > 0)) return a;
  const double t = std::clamp(dot(p - a, ab) / l2, 0.0, 1.0);
  return a + t * ab;
}

// Ericson, Real-Time Collision Detection 5.1.5, in double; a degenerate triangle (zero area) as its three edges.
Vec3d closest_on_tri(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  if (!(cross(ab, ac).sqrnorm() > 0)) {
    const Vec3d q[3] = {closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)};
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if ((q[i] - p).sqrnorm() < (q[k] - p).sqrnorm()) k = i;
    return q[k];
  }
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

struct RayEngine::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  double margin = 0;  // float rounding of the stored coordinates (object units): widens every float cull
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

// What the filtered second pass of a ray and the point query carry to their callbacks.
struct RayEngineAccess {
  struct RayPass {
    RTCIntersectContext ctx;  // first: the callback casts the context back to this
    const RayEngine* engine;
    Vec3d o, d;
    double tmin, tmax;
    RayHit best;
  };
  struct PointPass {
    const RayEngine* engine;
    Vec3d p;
    int group;
    ClosestHit best;
  };

  static void ray_filter(const RTCFilterFunctionNArguments* args) {
    auto* pass = reinterpret_cast<RayPass*>(args->context);
    const RayEngine& e = *pass->engine;
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] == 0) continue;
      args->valid[i] = 0;  // reject every float hit: the double one is kept in pass->best
      const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
      const auto& tri = e.tris_[prim];
      double t, b1, b2;
      if (!line_triangle(pass->o, pass->d, e.pts_[tri[0]], e.pts_[tri[1]], e.pts_[tri[2]], 1e-12, t, b1, b2)) continue;
      if (t < pass->tmin || t > pass->tmax) continue;
      if (pass->best.triangle < 0 || t < pass->best.t) {
        pass->best.triangle = static_cast<int>(prim);
        pass->best.t = t, pass->best.b1 = b1, pass->best.b2 = b2;
      }
    }
  }

  static bool point_query(RTCPointQueryFunctionArguments* args) {
    auto* pass = static_cast<PointPass*>(args->userPtr);
    const RayEngine& e = *pass->engine;
    const unsigned prim = args->primID;
    if (pass->group >= 0 && e.groups_[prim] != pass->group) return false;
    const auto& tri = e.tris_[prim];
    const Vec3d q = closest_on_tri(pass->p, e.pts_[tri[0]], e.pts_[tri[1]], e.pts_[tri[2]]);
    const double dist = (q - pass->p).norm();
    // Equal distances (a point over a shared edge): the lower triangle index, so answers do not depend on the order
    // the tree is walked in.
    if (pass->best.triangle >= 0 && !(dist < pass->best.distance) &&
        !(dist == pass->best.distance && static_cast<int>(prim) < pass->best.triangle))
      return false;
    pass->best.triangle = static_cast<int>(prim);
    pass->best.point = q;
    pass->best.distance = dist;
    args->query->radius = static_cast<float>(dist + e.impl_->margin);
    return true;
  }
};

RayEngine::RayEngine(std::vector<Vec3d> points, std::vector<std::array<int, 3>> triangles, std::vector<int> groups)
    : impl_(std::make_unique<Impl>()), pts_(std::move(points)), tris_(std::move(triangles)), groups_(std::move(groups)) {
  if (!groups_.empty() && groups_.size() != tris_.size()) throw UsageError("RayEngine: one group per triangle");
  if (groups_.empty()) groups_.assign(tris_.size(), 0);
  Vec3d lo(kInf), hi(-kInf);
  for (const auto& p : pts_) lo.minimize(p), hi.maximize(p);
  if (pts_.empty()) lo = hi = Vec3d(0, 0, 0);
  origin_ = 0.5 * (lo + hi);
  diagonal_ = (hi - lo).norm();
  impl_->margin = 8 * std::numeric_limits<float>::epsilon() * (0.5 * diagonal_) + std::numeric_limits<float>::min();

  impl_->device = rtcNewDevice("threads=0");
  if (!impl_->device) throw MeshError("", "Embree: no device (" + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::max<size_t>(pts_.size(), 1)));
  for (size_t i = 0; i < pts_.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(pts_[i][k] - origin_[k]);
  if (pts_.empty()) vb[0] = vb[1] = vb[2] = 0;
  auto* ib = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris_.size()));
  for (size_t i = 0; i < tris_.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int v = tris_[i][k];
      if (v < 0 || static_cast<size_t>(v) >= pts_.size()) throw UsageError("RayEngine: triangle " + std::to_string(i) + " indexes no point");
      ib[3 * i + k] = static_cast<unsigned>(v);
    }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

RayEngine::~RayEngine() = default;

Vec3d RayEngine::closest_on_triangle(size_t i, const Vec3d& p) const {
  const auto& t = tris_[i];
  return closest_on_tri(p, pts_[t[0]], pts_[t[1]], pts_[t[2]]);
}

bool RayEngine::nearest_hit(const Vec3d& o, const Vec3d& d, double tmin, double tmax, RayHit& hit) const {
  const double dn = d.norm();
  if (!(dn > 0) || tris_.empty()) return false;
  const Vec3d ul = d / dn;
  const Vec3d lo = o - origin_;
  // Pass 1, float: the nearest hit as Embree sees it.
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(lo[0]), rh.ray.org_y = static_cast<float>(lo[1]), rh.ray.org_z = static_cast<float>(lo[2]);
  rh.ray.dir_x = static_cast<float>(ul[0]), rh.ray.dir_y = static_cast<float>(ul[1]), rh.ray.dir_z = static_cast<float>(ul[2]);
  // The float origin is off by up to the margin: widen the range by it (the double pass applies the real one).
  const double m = impl_->margin;
  rh.ray.tnear = static_cast<float>(std::max(0.0, tmin * dn - m));
  rh.ray.tfar = static_cast<float>(std::min(tmax * dn + m, 3.0e38));
  rh.ray.mask = 0xFFFFFFFFu, rh.ray.flags = 0, rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  const double tf = rh.ray.tfar;
  RayHit best;
  {
    // The float triangle in double. Well inside it and not grazing, the double line hits it too and no other
    // triangle can come first by more than rounding: done.
    const auto& tri = tris_[rh.hit.primID];
    const Vec3d A = pts_[tri[0]], n = cross(pts_[tri[1]] - A, pts_[tri[2]] - A);
    const double cosine = std::abs(dot(n, ul)) / std::max(n.norm(), 1e-300);
    double t, b1, b2;
    const double inner = 1e-4;
    if (cosine > 1e-2 && line_triangle(o, ul, A, pts_[tri[1]], pts_[tri[2]], -inner, t, b1, b2) && t >= tmin * dn &&
        t <= tmax * dn) {
      best.triangle = static_cast<int>(rh.hit.primID), best.t = t, best.b1 = b1, best.b2 = b2;
    } else {
      // Near an edge or grazing: the double line may cross a triangle the float ray passed beside. Five float rays
      // (the ray and four copies moved sideways by the float error) report every triangle near the line up to a
      // little past the float hit; each is intersected in double, and the nearest wins.
      RayEngineAccess::RayPass pass;
      rtcInitIntersectContext(&pass.ctx);
      pass.ctx.filter = &RayEngineAccess::ray_filter;
      pass.engine = this;
      pass.o = o, pass.d = ul, pass.tmin = tmin * dn, pass.tmax = tmax * dn;
      const double slack = 1e-4 * diagonal_ + 16 * m / std::max(cosine, 1e-6);
      Vec3d s1 = cross(ul, std::abs(ul[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0));
      s1.normalize();
      const Vec3d s2 = cross(ul, s1);
      const Vec3d shifts[5] = {Vec3d(0, 0, 0), 4 * m * s1, -4 * m * s1, 4 * m * s2, -4 * m * s2};
      for (const Vec3d& sh : shifts) {
        RTCRayHit r2 = rh;
        const Vec3d so = lo + sh;
        r2.ray.org_x = static_cast<float>(so[0]), r2.ray.org_y = static_cast<float>(so[1]), r2.ray.org_z = static_cast<float>(so[2]);
        r2.ray.tnear = rh.ray.tnear;
        r2.ray.tfar = static_cast<float>(std::min(tf + slack, tmax * dn + m));
        r2.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(impl_->scene, &pass.ctx, &r2);
      }
      best = pass.best;
      if (best.triangle < 0) {
        // Every float hit falls outside its triangle in double: the float triangle, with a wider tolerance, else
        // Embree's own t and barycentrics.
        if (!line_triangle(o, ul, A, pts_[tri[1]], pts_[tri[2]], 1e-6, t, b1, b2)) t = tf, b1 = rh.hit.u, b2 = rh.hit.v;
        b1 = std::clamp(b1, 0.0, 1.0), b2 = std::clamp(b2, 0.0, 1.0 - b1);
        if (t < tmin * dn || t > tmax * dn) return false;
        best.triangle = static_cast<int>(rh.hit.primID), best.t = t, best.b1 = b1, best.b2 = b2;
      }
    }
  }
  const auto& tri = tris_[best.triangle];
  best.point = (1 - best.b1 - best.b2) * pts_[tri[0]] + best.b1 * pts_[tri[1]] + best.b2 * pts_[tri[2]];
  best.t /= dn;
  hit = best;
  return true;
}

bool RayEngine::closest_point(const Vec3d& p, double max_distance, ClosestHit& hit, int group) const {
  if (tris_.empty()) return false;
  const Vec3d lp = p - origin_;
  // Embree walks the tree in no particular order, so a query that starts with a wide radius visits much of it
  // before the radius shrinks. Start small and widen: a point near the surface (a scan's vertex near its cage) is
  // answered by the first, cheap query; a hit within radius r is the closest overall (anything closer is within r).
  double r = std::min(max_distance, std::max(diagonal_ * 0x1p-14, impl_->margin));
  while (true) {
    RayEngineAccess::PointPass pass;
    pass.engine = this;
    pass.p = p;
    pass.group = group;
    RTCPointQuery q;
    q.x = static_cast<float>(lp[0]), q.y = static_cast<float>(lp[1]), q.z = static_cast<float>(lp[2]);
    q.time = 0;
    q.radius = static_cast<float>(std::min(r + impl_->margin, 3.0e38));
    RTCPointQueryContext ctx;
    rtcInitPointQueryContext(&ctx);
    rtcPointQuery(impl_->scene, &q, &ctx, &RayEngineAccess::point_query, &pass);
    if (pass.best.triangle >= 0 && pass.best.distance <= r) {
      if (pass.best.distance > max_distance) return false;
      hit = pass.best;
      return true;
    }
    if (r >= max_distance) return false;
    r = std::min(max_distance, r * 2);
  }
}

}  // namespace texmap
