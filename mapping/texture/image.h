// A map in memory: float texels, 1 to 4 channels, row 0 at v = 0 (the bottom of the picture, as OBJ and Blender
// have it; converted once when the file is read).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace texmap {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> texels;  // row-major, row 0 = v = 0 (bottom), channels interleaved

  float at(int x, int y, int c) const { return texels[(static_cast<size_t>(y) * width + x) * channels + c]; }
  float& at(int x, int y, int c) { return texels[(static_cast<size_t>(y) * width + x) * channels + c]; }
};

// The image formats texmap lists, by file extension (case-insensitive). A map is opened only with the reader its
// extension names, and a file whose extension is not listed is refused before any reader sees its bytes: hostile data
// never reaches a reader texmap does not test.
//   read:  .png .jpg .jpeg .exr .tif .tiff .hdr .pfm .ppm .pgm .pnm .bmp .tga
//   write: .png .jpg .jpeg .exr .tif .tiff .hdr
bool is_readable_image(const std::string& path);
// The path's extension in lower case, with its dot ("" if none): the one place maps are told apart by name.
inline std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
  return ext;
}
bool is_writable_image(const std::string& path);
const char* readable_image_list();
const char* writable_image_list();

// Largest map texmap reads, in samples (width x height x channels): 2^30 (4 GiB as float).
constexpr size_t kMaxImageSamples = size_t(1) << 30;

// Reads any image OpenImageIO reads (PNG 8/16, EXR half/float, TIFF, JPEG, HDR, PFM) as raw data: no colour
// transform, 8- and 16-bit integers scaled to [0, 1]. Throws MeshError naming the file for an unreadable file and
// for a NaN or Inf texel (naming its x, y and channel).
Image read_image(const std::string& path);

// Every subimage (page) of a file, e.g. a multi-page TIFF, each as read_image reads one.
std::vector<Image> read_image_pages(const std::string& path);

// Writes an image (8-bit for .png/.jpg unless `bits16`, float for .exr/.hdr/.pfm), flipped back so row 0 is the
// top of the file; atomically (temporary file + rename).
void write_image(const Image& img, const std::string& path, bool bits16 = false);

// Threads OpenImageIO may use for decoding and encoding (its own pool, and OpenEXR's); 0 = its default (all cores).
void set_image_threads(int threads);

// The OpenImageIO module (libtexmap_imageio.so) is loaded on first use from: $TEXMAP_IMAGEIO_MODULE, next to the
// executable, the path registered here (a program built against an installed texmap gets the installed module's
// path from texmapConfig.cmake, below; the tests the build tree's, from tests/CMakeLists.txt), and the install path
// texmap was configured with.
void set_image_module_path(const std::string& path);
std::string image_module_path();  // the module loaded (loading it if needed), or "" if none loads
#ifdef TEXMAP_IMAGEIO_MODULE_PATH
namespace {  // every file of the program that includes this header registers the same path (a static's side effect)
[[maybe_unused]] const bool texmap_image_module_registered = (set_image_module_path(TEXMAP_IMAGEIO_MODULE_PATH), true);
}  // namespace
#endif

}  // namespace texmap
