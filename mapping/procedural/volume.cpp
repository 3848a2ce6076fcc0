#include "volume.h"

#include "mesh/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace texmap {

Volume::Volume(const std::vector<Image>& slices, const std::string& name) {
  if (slices.empty()) throw MeshError(name, "no slices");
  VolumeLevel l;
  l.nx = slices[0].width, l.ny = slices[0].height, l.nz = static_cast<int>(slices.size());
  l.v.resize(static_cast<size_t>(l.nx) * l.ny * l.nz);
  for (int z = 0; z < l.nz; ++z) {
    const Image& s = slices[z];
    if (s.width != l.nx || s.height != l.ny)
      throw MeshError(name, "slice " + std::to_string(z) + " is " + std::to_string(s.width) + " x " + std::to_string(s.height) +
                                ", the first is " + std::to_string(l.nx) + " x " + std::to_string(l.ny));
    for (int y = 0; y < l.ny; ++y)
      for (int x = 0; x < l.nx; ++x) l.v[(static_cast<size_t>(z) * l.ny + y) * l.nx + x] = s.at(x, y, 0);
  }
  levels_.push_back(std::move(l));
  while (levels_.back().nx > 1 || levels_.back().ny > 1 || levels_.back().nz > 1) {
    const VolumeLevel& a = levels_.back();
    VolumeLevel b;
    b.nx = (a.nx + 1) / 2, b.ny = (a.ny + 1) / 2, b.nz = (a.nz + 1) / 2;
    b.v.resize(static_cast<size_t>(b.nx) * b.ny * b.nz);
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          double s = 0;
          int n = 0;
          for (int zz = 2 * z; zz <= std::min(2 * z + 1, a.nz - 1); ++zz)
            for (int yy = 2 * y; yy <= std::min(2 * y + 1, a.ny - 1); ++yy)
              for (int xx = 2 * x; xx <= std::min(2 * x + 1, a.nx - 1); ++xx) s += a.at(xx, yy, zz), ++n;
          b.v[(static_cast<size_t>(z) * b.ny + y) * b.nx + x] = static_cast<float>(s / n);
        }
    levels_.push_back(std::move(b));
  }
}

double Volume::sample_level(int level, const Vec3d& w) const {
  const VolumeLevel& l = levels_[std::clamp(level, 0, static_cast<int>(levels_.size()) - 1)];
  auto axis = [](double c, int n, int& i0, int& i1, double& t) {
    const double x = std::clamp(c * n - 0.5, 0.0, static_cast<double>(n - 1));
    i0 = static_cast<int>(std::floor(x));
    i1 = std::min(i0 + 1, n - 1);
    t = x - i0;
  };
  int x0, x1, y0, y1, z0, z1;
  double tx, ty, tz;
  axis(w[0], l.nx, x0, x1, tx);
  axis(w[1], l.ny, y0, y1, ty);
  axis(w[2], l.nz, z0, z1, tz);
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double c00 = lerp(l.at(x0, y0, z0), l.at(x1, y0, z0), tx), c10 = lerp(l.at(x0, y1, z0), l.at(x1, y1, z0), tx);
  const double c01 = lerp(l.at(x0, y0, z1), l.at(x1, y0, z1), tx), c11 = lerp(l.at(x0, y1, z1), l.at(x1, y1, z1), tx);
  return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

double Volume::sample(const Vec3d& w, double h) const {
  const VolumeLevel& l0 = levels_[0];
  const double width = h * std::max({l0.nx, l0.ny, l0.nz});
  if (!(width > 1)) return sample_level(0, w);
  const double d = std::min<double>(levels_.size() - 1, std::log2(width));
  const int k = static_cast<int>(std::floor(d));
  if (k >= static_cast<int>(levels_.size()) - 1) return sample_level(k, w);
  const double t = d - k;
  return (1 - t) * sample_level(k, w) + t * sample_level(k + 1, w);
}

std::vector<std::string> volume_files(const std::string& spec) {
  if (spec.find('%') == std::string::npos) return {spec};
  // Exactly one integer conversion (%d, %3d, %03d): the pattern goes to snprintf.
  const size_t p = spec.find('%');
  size_t q = p + 1;
  while (q < spec.size() && std::isdigit(static_cast<unsigned char>(spec[q]))) ++q;
  if (q >= spec.size() || spec[q] != 'd' || spec.find('%', q) != std::string::npos || q - p > 4)
    throw UsageError(field("SolidOptions::volume") + " '" + spec + "': a numbered pattern takes exactly one %d, %3d or %03d");
  auto name = [&](int i) {
    char b[4096];
    std::snprintf(b, sizeof b, spec.c_str(), i);
    return std::string(b);
  };
  std::vector<std::string> files;
  const int first = std::filesystem::exists(name(0)) ? 0 : 1;
  for (int i = first; std::filesystem::exists(name(i)); ++i) files.push_back(name(i));
  if (files.empty()) throw MeshError(spec, "no slice found (tried " + name(0) + " and " + name(1) + ")");
  return files;
}

Volume read_volume(const std::string& spec) {
  if (spec.find('%') != std::string::npos) {
    std::vector<Image> slices;
    for (const std::string& f : volume_files(spec)) slices.push_back(read_image(f));
    return Volume(slices, spec);
  }
  return Volume(read_image_pages(spec), spec);
}

}  // namespace texmap
