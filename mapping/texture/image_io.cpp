// The one place that talks to OpenImageIO for reading and writing pictures. Built as a module that texmap loads
// only when a command reads or writes an image (image_loader.cpp): OpenImageIO brings 260 shared libraries whose
// loading costs 0.3 s at every start of the program otherwise.
#include "image.h"

#include "mesh/atomic_file.h"
#include "mesh/diagnostics.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace texmap {

Image read_subimage(OIIO::ImageInput& in, const std::string& path, int sub, const OIIO::ImageSpec& spec);

Image read_image_oiio(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MeshError(path, "cannot read: no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw MeshError(path, "cannot read image: " + OIIO::geterror());
  Image img = read_subimage(*in, path, 0, in->spec());
  in->close();
  return img;
}

std::vector<Image> read_pages_oiio(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MeshError(path, "cannot read: no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw MeshError(path, "cannot read image: " + OIIO::geterror());
  std::vector<Image> pages;
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) pages.push_back(read_subimage(*in, path, sub, in->spec()));
  in->close();
  return pages;
}

Image read_subimage(OIIO::ImageInput& in_ref, const std::string& path, int sub, const OIIO::ImageSpec& spec) {
  OIIO::ImageInput* in = &in_ref;
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw MeshError(path, "image has no pixels");
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = std::min(spec.nchannels, 4);
  std::vector<float> top_down(static_cast<size_t>(img.width) * img.height * spec.nchannels);
  if (!in->read_image(sub, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, top_down.data()))
    throw MeshError(path, "cannot read image (page " + std::to_string(sub) + "): " + in->geterror());
  img.texels.resize(static_cast<size_t>(img.width) * img.height * img.channels);
  for (int y = 0; y < img.height; ++y) {
    const int src_row = img.height - 1 - y;  // the file's top row is v = 1
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < img.channels; ++c) {
        const float t = top_down[(static_cast<size_t>(src_row) * img.width + x) * spec.nchannels + c];
        if (!std::isfinite(t))
          throw MeshError(path, "texel (x " + std::to_string(x) + ", y " + std::to_string(src_row) + " from the top, channel " +
                                    std::to_string(c) + ") is " + (std::isnan(t) ? "NaN" : "infinite"));
        img.at(x, y, c) = t;
      }
  }
  return img;
}

void write_image_oiio(const Image& img, const std::string& path, bool bits16) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool is_float = ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : bits16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  AtomicFile af(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw MeshError(path, "cannot write image: " + OIIO::geterror());
  OIIO::ImageSpec spec(img.width, img.height, img.channels, type);
  if (!out->open(af.temp_path(), spec)) throw MeshError(path, "cannot write image: " + out->geterror());
  std::vector<float> top_down(img.texels.size());
  const size_t row = static_cast<size_t>(img.width) * img.channels;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(img.texels.data() + static_cast<size_t>(img.height - 1 - y) * row, row, top_down.data() + static_cast<size_t>(y) * row);
  if (!out->write_image(OIIO::TypeDesc::FLOAT, top_down.data()) || !out->close())
    throw MeshError(path, "cannot write image: " + out->geterror());
  af.commit();
}


}  // namespace texmap

// Runs `work`, turning an exception into text and a code (1: bad input, 2: anything else): no exception may cross the
// module boundary.
template <class F>
static int guarded(std::string* error, F&& work) {
  try {
    work();
    return 0;
  } catch (const texmap::MeshError& e) {
    *error = e.diagnostic().message;
    return 1;
  } catch (const std::exception& e) {
    *error = e.what();
    return 2;
  }
}

// The module's entry points: errors come back as text (no exception crosses the module boundary).
extern "C" {
__attribute__((visibility("default"))) int texmap_module_read_image(const char* path, texmap::Image* out, std::string* error) {
  return guarded(error, [&] { *out = texmap::read_image_oiio(path); });
}
__attribute__((visibility("default"))) int texmap_module_read_pages(const char* path, std::vector<texmap::Image>* out,
                                                                     std::string* error) {
  return guarded(error, [&] { *out = texmap::read_pages_oiio(path); });
}
__attribute__((visibility("default"))) int texmap_module_write_image(const texmap::Image* img, const char* path, int bits16,
                                                                      std::string* error) {
  return guarded(error, [&] { texmap::write_image_oiio(*img, path, bits16 != 0); });
}
}
