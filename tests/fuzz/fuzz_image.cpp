// libFuzzer target: maps read through the image module (OpenImageIO behind texmap's own checks). The first byte
// picks the extension, so each listed reader is reached with any bytes, as a file misnamed by a user would be.
#include "fuzz_target.h"
#include "mapping/texture/image.h"
#include "mesh/diagnostics.h"

#include <cmath>

TEXMAP_FUZZ_TARGET(image) {
  static const char* const kExt[] = {".png", ".jpg", ".exr", ".tif", ".hdr", ".pfm", ".ppm", ".bmp", ".tga", ".pgm"};
  if (size < 1) return 0;
  const char* ext = kExt[data[0] % (sizeof kExt / sizeof kExt[0])];
  const std::string path = texmap::fuzz::scratch_file(data + 1, size - 1, ext);
  try {
    const texmap::Image img = texmap::read_image(path);
    if (static_cast<size_t>(img.width) * img.height * img.channels != img.texels.size())
      texmap::fuzz::finding("image size does not match its texels");
    for (float t : img.texels)
      if (!std::isfinite(t)) texmap::fuzz::finding("a texel is not finite");
  } catch (const texmap::MeshError&) {
  }
  return 0;
}
