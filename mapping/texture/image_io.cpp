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
#include <cerrno>
#include <cstring>
#include <cctype>
#include <cstdio>
#include <memory>
#include <vector>
#include <sys/stat.h>

namespace texmap {

Image read_subimage(OIIO::ImageInput& in, const std::string& path, int sub, const OIIO::ImageSpec& spec);

namespace {

// The file a header check reads before OpenImageIO opens it; closed when the check returns or throws.
using FileHandle = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;
FileHandle open_to_check(const std::string& path) {
  FileHandle f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw MeshError(path, std::string("cannot read: ") + std::strerror(errno));
  return f;
}

// OpenEXR allocates what its header declares before texmap can see the spec: a 615-byte file whose 'string'
// attribute claims 1.9 GB made it allocate 2 GB over 5 s (found by the fuzzer). The header is walked here first
// (OpenEXR's layout: magic, version, then per part name\0 type\0 int32 size, value, ..., an empty name ending a
// header, an empty header ending a multi-part file) and every attribute size is checked against the bytes left, and
// every data window against what the file can hold, before OpenEXR opens it.
void check_exr_header(const std::string& path, uint64_t file_bytes) {
  const FileHandle file = open_to_check(path);
  std::FILE* f = file.get();
  uint64_t at = 0;
  auto bytes = [&](void* out, size_t n) {
    if (std::fread(out, 1, n, f) != n) throw MeshError(path, "not a valid OpenEXR file: the header is truncated");
    at += n;
  };
  auto word = [&](int max) {
    std::string w;
    for (int i = 0;; ++i) {
      char c;
      bytes(&c, 1);
      if (c == '\0') return w;
      if (i >= max) throw MeshError(path, "not a valid OpenEXR file: a header name is longer than " + std::to_string(max));
      w += c;
    }
  };
  unsigned char head[8];
  bytes(head, 8);
  if (!(head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01)) return;  // OpenEXR says what it is
  const uint32_t flags = (uint32_t(head[5]) | uint32_t(head[6]) << 8 | uint32_t(head[7]) << 16) << 8;
  const bool multipart = flags & 0x1000;
  const int max_name = (flags & 0x400) ? 255 : 31;
  for (int part = 0; part < 100000; ++part) {
    std::string name = word(max_name);
    if (name.empty()) {
      if (part == 0) throw MeshError(path, "not a valid OpenEXR file: an empty header");
      return;  // the empty header that ends a multi-part file
    }
    for (int attr = 0; attr < 100000 && !name.empty(); ++attr) {
      const std::string type = word(max_name);
      unsigned char sz[4];
      bytes(sz, 4);
      const int32_t size = static_cast<int32_t>(uint32_t(sz[0]) | uint32_t(sz[1]) << 8 | uint32_t(sz[2]) << 16 | uint32_t(sz[3]) << 24);
      if (size < 0 || static_cast<uint64_t>(size) > file_bytes - at)
        throw MeshError(path, "OpenEXR header attribute '" + excerpt(name, 40) + "' declares " + std::to_string(size) +
                                  " bytes, more than the " + std::to_string(file_bytes) + "-byte file holds (corrupt or hostile)");
      if (type == "box2i" && size == 16) {
        int32_t b[4];
        bytes(b, 16);
        const double w = double(b[2]) - b[0] + 1, h = double(b[3]) - b[1] + 1;
        if (!(w > 0 && h > 0) || w * h > 4096.0 * double(file_bytes) + 65536.0 || w * h > double(kMaxImageSamples))
          throw MeshError(path, "OpenEXR header '" + excerpt(name, 40) + "' declares " + std::to_string(int64_t(w)) + " x " +
                                    std::to_string(int64_t(h)) + " pixels, more than a " + std::to_string(file_bytes) +
                                    "-byte file can hold (corrupt or hostile)");
      } else if (std::fseek(f, size, SEEK_CUR) != 0) {
        throw MeshError(path, "not a valid OpenEXR file: the header is truncated");
      } else {
        at += static_cast<uint64_t>(size);
      }
      name = word(max_name);
    }
    if (!multipart) return;
  }
  throw MeshError(path, "OpenEXR file declares too many parts or attributes");
}

// OpenImageIO 2.4's JPEG reader trusts the lengths inside a Photoshop APP13 (IPTC) block: the block's size and each
// record's, read past the marker's end (found by the fuzzer: a 44-byte marker whose block claimed 89 bytes and a
// record 84, AddressSanitizer's heap-buffer-overflow in decode_iptc_iim). The markers are walked here first, as
// libjpeg walks them (garbage between markers skipped, up to the start of scan), and every IPTC block OpenImageIO would
// decode is checked to lie within its marker, record by record, before OpenImageIO opens the file.
void check_jpeg_markers(const std::string& path) {
  const FileHandle file = open_to_check(path);
  std::FILE* f = file.get();
  auto byte = [&]() { return std::fgetc(f); };
  if (byte() != 0xFF || byte() != 0xD8) return;  // not a JPEG: the reader says so
  for (int markers = 0; markers < 100000; ++markers) {
    int c = byte();
    while (c != EOF && c != 0xFF) c = byte();  // (bytes between markers: skipped, as libjpeg does)
    while (c == 0xFF) c = byte();              // fill bytes
    if (c == EOF || c == 0xDA || c == 0xD9) return;  // the scan starts (or the image ends): no more markers
    if (c == 0x00 || c == 0x01 || (c >= 0xD0 && c <= 0xD7)) continue;  // markers without a length
    const int hi = byte(), lo = byte();
    if (hi == EOF || lo == EOF) return;
    const int length = (hi << 8 | lo) - 2;
    if (length < 0) return;
    if (c != 0xED) {
      if (std::fseek(f, length, SEEK_CUR) != 0) return;
      continue;
    }
    std::vector<unsigned char> p(static_cast<size_t>(length));
    if (std::fread(p.data(), 1, p.size(), f) != p.size()) return;  // truncated: libjpeg stops there too
    static const char kSig[] = "Photoshop 3.0";  // OpenImageIO compares it with strcmp: its NUL is read too
    if (p.size() < 13 || std::memcmp(p.data(), kSig, 13) != 0) continue;
    auto refuse = [&](const std::string& what) {
      throw MeshError(path, "JPEG APP13 (Photoshop IPTC) marker of " + std::to_string(p.size()) + " bytes: " + what +
                                " (corrupt or hostile)");
    };
    if (p.size() < 14) refuse("its signature runs to the marker's end");
    if (p[13] != 0) continue;
    if (p.size() < 18) refuse("truncated after the signature");
    if (std::memcmp(p.data() + 14, "8BIM", 4) != 0) continue;
    if (p.size() < 20) refuse("truncated after 8BIM");
    if ((p[18] << 8 | p[19]) != 1028) continue;
    if (p.size() < 26) refuse("truncated in the IPTC block's header");
    const size_t segment = static_cast<size_t>(p[24] << 8 | p[25]);
    // OpenImageIO's loop: while bytes remain in the block and the next starts 1C 01 or 1C 02, a record of 5 header
    // bytes and its declared size. Every byte it would read must lie within the marker.
    size_t at = 26;
    long remaining = static_cast<long>(segment);
    while (remaining > 0) {
      if (at >= p.size()) refuse("its IPTC block declares " + std::to_string(segment) + " bytes, more than the marker holds");
      if (p[at] != 0x1C) break;
      if (at + 1 >= p.size()) refuse("an IPTC record runs past the marker's end");
      if (p[at + 1] != 0x01 && p[at + 1] != 0x02) break;
      if (at + 5 > p.size()) refuse("an IPTC record's header runs past the marker's end");
      const size_t size = static_cast<size_t>(p[at + 3] << 8 | p[at + 4]);
      if (at + 5 + size > p.size())
        refuse("an IPTC record declares " + std::to_string(size) + " bytes, more than the marker holds");
      at += 5 + size;
      remaining -= static_cast<long>(5 + size);
    }
  }
}

// Opens a map with the one reader its extension names: OpenImageIO's own open() falls back to every other reader when
// that one fails, which sent IFF data in a file named .png to the IFF reader (heap corruption in OpenImageIO 2.4).
// Only regular files are opened (a FIFO would block forever).
std::unique_ptr<OIIO::ImageInput> open_image(const std::string& path, uint64_t& file_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw MeshError(path, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw MeshError(path, "cannot read: is a folder");
  if (!S_ISREG(st.st_mode)) throw MeshError(path, "cannot read: not a regular file (a FIFO, device or socket)");
  file_bytes = static_cast<uint64_t>(st.st_size);
  if (lower_extension(path) == ".exr") check_exr_header(path, file_bytes);
  if (lower_extension(path) == ".jpg" || lower_extension(path) == ".jpeg") check_jpeg_markers(path);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(path);  // chosen by the extension only
  if (!in) throw MeshError(path, "cannot read image: " + OIIO::geterror());
  if (!in->valid_file(path)) throw MeshError(path, std::string("not a valid ") + in->format_name() + " file (corrupt, or named with the wrong extension)");
  // Maps are data: the texels as the file stores them. OpenImageIO by default multiplies the colour of a file with
  // unassociated alpha (PNG, TGA, most TIFF) by its alpha, in linear light for a gamma-tagged PNG, so an RGBA height or
  // normal map would read darker wherever its alpha is below 1.
  OIIO::ImageSpec spec, config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  if (!in->open(path, spec, config)) throw MeshError(path, "cannot read image: " + in->geterror());
  return in;
}

// The size a header declares is checked against a limit and against what the file can hold before a texel is
// allocated: a 31-byte PPM header declaring 20000 x 20000 must not allocate gigabytes. No format texmap reads packs
// more than about 1000 samples into a byte (deflate's limit is 1032:1; JPEG needs at least 2 bits per 8 x 8 block).
void check_declared_size(const std::string& path, const OIIO::ImageSpec& spec, uint64_t file_bytes) {
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1) {
    if (spec.depth > 1) throw MeshError(path, "volume images (depth > 1) are not read as maps");
    throw MeshError(path, "image has no pixels");
  }
  const double samples = double(spec.width) * double(spec.height) * double(spec.nchannels);
  if (samples > double(kMaxImageSamples))
    throw MeshError(path, "image header declares " + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " x " +
                              std::to_string(spec.nchannels) + " samples, more than texmap's limit of 2^30");
  if (samples > 4096.0 * double(file_bytes) + 65536.0)
    throw MeshError(path, "image header declares " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                              " pixels, more than a " + std::to_string(file_bytes) + "-byte file can hold (corrupt or truncated)");
}

}  // namespace

Image read_image_oiio(const std::string& path) {
  uint64_t bytes = 0;
  auto in = open_image(path, bytes);
  check_declared_size(path, in->spec(), bytes);
  Image img = read_subimage(*in, path, 0, in->spec());
  in->close();
  return img;
}

std::vector<Image> read_pages_oiio(const std::string& path) {
  uint64_t bytes = 0;
  auto in = open_image(path, bytes);
  std::vector<Image> pages;
  double total = 0;
  for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
    check_declared_size(path, in->spec(), bytes);
    total += double(in->spec().width) * in->spec().height * in->spec().nchannels;
    if (total > double(kMaxImageSamples)) throw MeshError(path, "the pages together hold more than texmap's limit of 2^30 samples");
    pages.push_back(read_subimage(*in, path, sub, in->spec()));
  }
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
  // A truncated or corrupt file must be an error, never a map of the decoder's fill value: OpenImageIO's JPEG and PNG
  // readers can return success and leave the problem only in the error queue.
  const bool ok = in->read_image(sub, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, top_down.data());
  const std::string err = in->geterror();
  if (!ok || !err.empty())
    throw MeshError(path, "cannot read image (page " + std::to_string(sub) + "): " + (err.empty() ? std::string("corrupt or truncated") : err));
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
  const std::string ext = lower_extension(path);
  const bool is_float = ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : bits16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  AtomicFile af(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw MeshError(path, "cannot write image: " + OIIO::geterror());
  OIIO::ImageSpec spec(img.width, img.height, img.channels, type);
  // The texels as they are: without this OpenImageIO takes the colour for premultiplied and divides it by alpha
  // before writing a format that stores unassociated alpha (PNG, TIFF), so a baked colour of 0.5 with alpha 0.5
  // was stored as 1.0.
  spec.attribute("oiio:UnassociatedAlpha", 1);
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
__attribute__((visibility("default"))) void texmap_module_set_threads(int threads) {
  OIIO::attribute("threads", threads);
  OIIO::attribute("exr_threads", threads);
}
__attribute__((visibility("default"))) int texmap_module_write_image(const texmap::Image* img, const char* path, int bits16,
                                                                      std::string* error) {
  return guarded(error, [&] { texmap::write_image_oiio(*img, path, bits16 != 0); });
}
}
