#include "bezier_patches.h"

#include "mesh/atomic_file.h"
#include "mesh/diagnostics.h"
#include "mesh/file_bytes.h"
#include "mesh/text_number.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace texmap {

namespace {

// Whitespace-separated numbers of one line; false if a token is not a number.
bool parse_numbers(const std::string& line, std::vector<double>& out) {
  out.clear();
  const char* p = line.data();
  const char* end = p + line.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p == end) break;
    if (*p == '+') ++p;  // from_chars takes no leading '+'
    double x;
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || (r.ptr < end && *r.ptr != ' ' && *r.ptr != '\t' && *r.ptr != '\r')) return false;
    out.push_back(x);
    p = r.ptr;
  }
  return true;
}

void bernstein(double x, double B[4], double D[4]) {
  const double y = 1 - x;
  B[0] = y * y * y, B[1] = 3 * x * y * y, B[2] = 3 * x * x * y, B[3] = x * x * x;
  D[0] = -3 * y * y, D[1] = 3 * y * y - 6 * x * y, D[2] = 6 * x * y - 3 * x * x, D[3] = 3 * x * x;
}

// Control points of edge k of a patch, from corner k to corner k + 1.
std::array<Vec3d, 4> edge_points(const BezierPatch& p, int k) {
  std::array<Vec3d, 4> e;
  for (int i = 0; i < 4; ++i) {
    switch (k) {
      case 0: e[i] = p.cp[0][i]; break;
      case 1: e[i] = p.cp[i][3]; break;
      case 2: e[i] = p.cp[3][3 - i]; break;
      default: e[i] = p.cp[3 - i][0]; break;
    }
  }
  return e;
}

using Key3 = std::array<double, 3>;
Key3 key(const Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::vector<BezierPatch> read_bpt(const std::string& path) {
  const FileBytes file(path);  // regular files only: a FIFO or /dev/zero is refused, not read forever
  const std::string_view data = file.view();
  if (std::memchr(data.data(), '\0', data.size())) throw MeshError(path, "not a text .bpt file (contains NUL bytes)");
  size_t pos = 0;
  std::string line;
  long ln = 0;
  std::vector<double> nums;
  auto getline = [&] {
    if (pos >= data.size()) return false;
    size_t e = data.find('\n', pos);
    if (e == std::string_view::npos) e = data.size();
    line.assign(data.substr(pos, e - pos));
    pos = e + 1;
    return true;
  };
  // Next non-empty line, or throws naming what was expected.
  auto next = [&](const std::string& what) {
    while (getline()) {
      ++ln;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return;
    }
    throw MeshError(path, ln, "the file ends where " + what + " was expected");
  };
  next("the number of patches");
  if (!parse_numbers(line, nums) || nums.size() != 1 || nums[0] < 1 || nums[0] != std::floor(nums[0]) || nums[0] > 1e7)
    throw MeshError(path, ln, "the first line must be the number of patches (a positive integer), not '" + excerpt(line) + "'");
  const size_t n = static_cast<size_t>(nums[0]);
  // A patch takes at least 17 lines ("3 3" and 16 points of "x y z"): 4 + 16 * 6 bytes. A count the rest of the file
  // cannot hold is refused before anything is allocated.
  const size_t min_patch_bytes = 4 + 16 * 6 - 1;
  if (n > (data.size() - std::min(pos, data.size())) / min_patch_bytes + 1)
    throw MeshError(path, ln, "the first line announces " + std::to_string(n) + " patches, more than the " +
                                  std::to_string(data.size()) + "-byte file can hold (truncated?)");
  std::vector<BezierPatch> patches(n);
  for (size_t p = 0; p < n; ++p) {
    const std::string which = "patch " + std::to_string(p);
    next("the degree line '3 3' of " + which);
    if (!parse_numbers(line, nums) || nums.size() != 2)
      throw MeshError(path, ln, which + ": expected the degree line '3 3', got '" + excerpt(line) + "'");
    if (nums[0] != 3 || nums[1] != 3)
      throw MeshError(path, ln, which + ": degree " + excerpt(line) + ": only bicubic patches (3 3) are supported");
    for (int i = 0; i < 16; ++i) {
      next("control point " + std::to_string(i) + " of " + which);
      if (!parse_numbers(line, nums) || nums.size() != 3)
        throw MeshError(path, ln, which + ", control point " + std::to_string(i) + ": expected 'x y z', got '" + excerpt(line) + "'");
      for (double x : nums)
        if (!std::isfinite(x))
          throw MeshError(path, ln, which + ", control point " + std::to_string(i) + ": not a finite number");
      patches[p].cp[i / 4][i % 4] = Vec3d(nums[0], nums[1], nums[2]);
    }
  }
  while (getline()) {
    ++ln;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      throw MeshError(path, ln, "unexpected content after the " + std::to_string(n) + " patches the first line announced");
  }
  return patches;
}

void write_bpt(const std::vector<BezierPatch>& patches, const std::string& path) {
  AtomicFile af(path);
  OutFile out(af);
  std::string s = std::to_string(patches.size()) + "\n";
  for (const BezierPatch& p : patches) {
    s += "3 3\n";
    for (int i = 0; i < 16; ++i) {
      const Vec3d& c = p.cp[i / 4][i % 4];
      for (int k = 0; k < 3; ++k) {
        append_number(s, c[k]);
        s += k < 2 ? ' ' : '\n';
      }
    }
  }
  out.write(s);
  out.close();
  af.commit();
}

void evaluate_bezier(const BezierPatch& p, double s, double t, Vec3d& P, Vec3d& Ds, Vec3d& Dt, Vec3d* Dst) {
  double Bs[4], Ts[4], Bt[4], Tt[4];
  bernstein(s, Bs, Ts);
  bernstein(t, Bt, Tt);
  P = Ds = Dt = Vec3d(0, 0, 0);
  Vec3d M(0, 0, 0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3d& c = p.cp[i][j];
      P += (Bt[i] * Bs[j]) * c;
      Ds += (Bt[i] * Ts[j]) * c;
      Dt += (Tt[i] * Bs[j]) * c;
      M += (Tt[i] * Ts[j]) * c;
    }
  if (Dst) *Dst = M;
}

BezierPatches::BezierPatches(std::vector<BezierPatch> patches) : patches_(std::move(patches)) {
  const size_t nf = patches_.size();
  vertex_.resize(nf), edge_.resize(nf), reversed_.resize(nf), scale_.resize(nf);
  std::map<std::array<Key3, 4>, int> eid;
  for (size_t f = 0; f < nf; ++f) {
    const BezierPatch& p = patches_[f];
    Vec3d lo = p.cp[0][0], hi = p.cp[0][0];
    for (const auto& row : p.cp)
      for (const Vec3d& c : row) lo.minimize(c), hi.maximize(c);
    scale_[f] = std::max((hi - lo).norm(), std::max(lo.norm(), hi.norm()) * 1e-8);
    for (int k = 0; k < 4; ++k) {
      const std::array<Vec3d, 4> e = edge_points(p, k);
      const std::array<Key3, 4> fwd = {key(e[0]), key(e[1]), key(e[2]), key(e[3])};
      const std::array<Key3, 4> rev = {fwd[3], fwd[2], fwd[1], fwd[0]};
      const bool r = rev < fwd;
      const auto it = eid.emplace(r ? rev : fwd, static_cast<int>(eid.size()));
      if (it.second) edge_collapsed_.push_back(e[0] == e[1] && e[1] == e[2] && e[2] == e[3]);
      edge_[f][k] = it.first->second;
      reversed_[f][k] = r;
    }
  }
  // Vertices by welding along shared edges, not by position: two patch corners are one vertex when a chain of shared
  // (or collapsed) edges joins them. Corners that only touch (the teapot's handle meets its body at one corner) stay
  // separate vertices; welding them by position made a non-manifold vertex that tore 4 handle triangles away.
  std::vector<int> parent(4 * nf);
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](int a, int b) { parent[find(a)] = find(b); };
  // The first patch edge seen with each edge id, by its corners in the edge's canonical direction.
  std::vector<std::array<int, 2>> first(eid.size(), {-1, -1});
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 4; ++k) {
      int a = static_cast<int>(4 * f + k), b = static_cast<int>(4 * f + (k + 1) % 4);
      if (reversed_[f][k]) std::swap(a, b);
      const int e = edge_[f][k];
      if (edge_collapsed_[e]) unite(a, b);  // a collapsed edge is one point of its own patch
      if (first[e][0] < 0) {
        first[e] = {a, b};
      } else {
        unite(first[e][0], a);
        unite(first[e][1], b);
      }
    }
  std::vector<int> id(4 * nf, -1);
  int next = 0;
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 4; ++k) {
      int& r = id[find(static_cast<int>(4 * f + k))];
      if (r < 0) r = next++;
      vertex_[f][k] = r;
    }
  num_vertices_ = static_cast<size_t>(next);
}

size_t BezierPatches::collapsed_edges() const { return std::count(edge_collapsed_.begin(), edge_collapsed_.end(), 1); }

void BezierPatches::evaluate(size_t f, const double st[2], LimitSample& out) const {
  const BezierPatch& p = patches_[f];
  const double s = st[0], t = st[1];
  Vec3d M;
  evaluate_bezier(p, s, t, out.P, out.Du, out.Dv, &M);
  const double eps = 1e-12 * scale_[f];
  // At a collapsed edge the derivative along it vanishes; its direction's limit is the mixed derivative, signed
  // by the side the surface lies on.
  if (out.Du.norm() <= eps) out.Du = (t < 0.5 ? 1.0 : -1.0) * M;
  if (out.Dv.norm() <= eps) out.Dv = (s < 0.5 ? 1.0 : -1.0) * M;
  if (cross(out.Du, out.Dv).norm() > eps * eps) return;
  // Still degenerate (a corner where more of the net collapses): the direction from just inside the patch.
  for (double h : {1e-7, 1e-5, 1e-3}) {
    const double s2 = s + h * (0.5 - s), t2 = t + h * (0.5 - t);
    Vec3d P2, Ds, Dt;
    evaluate_bezier(p, s2, t2, P2, Ds, Dt);
    if (cross(Ds, Dt).norm() > eps * eps) {
      out.Du = Ds, out.Dv = Dt;
      return;
    }
  }
}

}  // namespace texmap
