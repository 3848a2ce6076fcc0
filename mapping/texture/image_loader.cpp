// read_image / write_image through the OpenImageIO module (image_io.cpp), loaded on first use.
#include "image.h"

#include "mesh/diagnostics.h"

#include <dlfcn.h>
#include <filesystem>
#include <atomic>
#include <mutex>

namespace texmap {
namespace {

using ReadFn = int (*)(const char*, Image*, std::string*);
using WriteFn = int (*)(const Image*, const char*, int, std::string*);
using PagesFn = int (*)(const char*, std::vector<Image>*, std::string*);
using ThreadsFn = void (*)(int);

std::atomic<int> image_threads{0};              // set_image_threads(): applied when the module loads,
std::atomic<ThreadsFn> loaded_threads{nullptr};  // and at once once it has

std::mutex registered_mu;
std::string& registered_path() {
  static std::string p;
  return p;
}

struct Module {
  std::string path;
  ReadFn read = nullptr;
  WriteFn write = nullptr;
  PagesFn pages = nullptr;
  ThreadsFn threads = nullptr;
  std::string error;
};

const Module& module() {
  static Module m;
  static std::once_flag once;
  std::call_once(once, [] {
    // TEXMAP_IMAGEIO_MODULE, then next to the executable, then the path registered (a program built against the
    // installed texmap, or the tests against the build tree: TEXMAP_IMAGEIO_MODULE_PATH in image.h), then where
    // `cmake --install` put it beside the libraries. No build-tree path is baked into the library.
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("TEXMAP_IMAGEIO_MODULE")) candidates.push_back(env);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path() / "libtexmap_imageio.so").string());
    {
      std::lock_guard<std::mutex> lock(registered_mu);
      if (!registered_path().empty()) candidates.push_back(registered_path());
    }
#ifdef TEXMAP_IMAGEIO_INSTALL_PATH  // (the fuzz build has no install)
    candidates.push_back(TEXMAP_IMAGEIO_INSTALL_PATH);
#endif
    void* h = nullptr;
    for (const auto& c : candidates) {
      if (!std::filesystem::exists(c, ec)) continue;
      h = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (h) {
        m.path = c;
        break;
      }
      m.error = dlerror();
    }
    if (!h) {
      if (m.error.empty()) m.error = "module libtexmap_imageio.so not found (set TEXMAP_IMAGEIO_MODULE)";
      return;
    }
    m.read = reinterpret_cast<ReadFn>(dlsym(h, "texmap_module_read_image"));
    m.write = reinterpret_cast<WriteFn>(dlsym(h, "texmap_module_write_image"));
    m.pages = reinterpret_cast<PagesFn>(dlsym(h, "texmap_module_read_pages"));
    m.threads = reinterpret_cast<ThreadsFn>(dlsym(h, "texmap_module_set_threads"));
    if (!m.read || !m.write || !m.pages || !m.threads) m.error = "libtexmap_imageio.so lacks its entry points";
    else {
      if (image_threads > 0) m.threads(image_threads);
      loaded_threads = m.threads;
    }
  });
  return m;
}

bool listed(const std::string& path, std::initializer_list<const char*> exts) {
  const std::string e = lower_extension(path);
  for (const char* x : exts)
    if (e == x) return true;
  return false;
}

void check_readable(const std::string& path) {
  if (!is_readable_image(path))
    throw MeshError(path, "not an image format texmap reads (by extension: " + std::string(readable_image_list()) + ")");
}

}  // namespace

bool is_readable_image(const std::string& path) {
  return listed(path, {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff", ".hdr", ".pfm", ".ppm", ".pgm", ".pnm", ".bmp", ".tga"});
}
bool is_writable_image(const std::string& path) {
  return listed(path, {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff", ".hdr"});
}
const char* readable_image_list() { return ".png .jpg .jpeg .exr .tif .tiff .hdr .pfm .ppm .pgm .pnm .bmp .tga"; }
const char* writable_image_list() { return ".png .jpg .jpeg .exr .tif .tiff .hdr"; }

void set_image_module_path(const std::string& path) {
  std::lock_guard<std::mutex> lock(registered_mu);
  registered_path() = path;
}
std::string image_module_path() {
  const Module& m = module();
  return m.read ? m.path : std::string();
}

void set_image_threads(int threads) {
  image_threads = threads;
  if (ThreadsFn f = loaded_threads.load()) f(threads);  // else applied when the module loads (on first use)
}

Image read_image(const std::string& path) {
  const Module& m = module();
  check_readable(path);
  if (!m.read) throw MeshError(path, "cannot read images: " + m.error);
  Image img;
  std::string err;
  if (m.read(path.c_str(), &img, &err) != 0) throw MeshError(path, err);
  return img;
}

std::vector<Image> read_image_pages(const std::string& path) {
  const Module& m = module();
  check_readable(path);
  if (!m.pages) throw MeshError(path, "cannot read images: " + m.error);
  std::vector<Image> pages;
  std::string err;
  if (m.pages(path.c_str(), &pages, &err) != 0) throw MeshError(path, err);
  return pages;
}

void write_image(const Image& img, const std::string& path, bool bits16) {
  const Module& m = module();
  if (!is_writable_image(path))
    throw MeshError(path, "not an image format texmap writes (by extension: " + std::string(writable_image_list()) + ")");
  if (!m.write) throw MeshError(path, "cannot write images: " + m.error);
  std::string err;
  if (m.write(&img, path.c_str(), bits16 ? 1 : 0, &err) != 0) throw MeshError(path, err);
}

}  // namespace texmap
