#include "geometry/closed_surface.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

#include "geometry/stl_module/stl_module.h"

namespace undex {

namespace {

/// The STL module's file: beside the running executable (build/bin/ for undex and its
/// tests alike).
std::filesystem::path modulePath() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path(".") : exe.parent_path()) / "undex_stl.so";
}

}  // namespace

struct ClosedSurface::Impl {
  void* library = nullptr;  ///< dlopen's handle, one reference per surface
  const UndexStlModule* module = nullptr;
  UndexStlMesh* mesh = nullptr;
  ~Impl() {
    if (mesh) module->destroy(mesh);
    if (library) dlclose(library);
  }
};

ClosedSurface::ClosedSurface() : impl_(std::make_unique<Impl>()) {}
ClosedSurface::~ClosedSurface() = default;

std::shared_ptr<const ClosedSurface> ClosedSurface::readStl(const std::string& path) {
  // VTK reports a missing file only on its own error stream: look first, to say why.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(fmt::format("no such file: {}", path));
  if (!std::ifstream(path)) throw std::runtime_error(fmt::format("cannot read {}", path));
  std::shared_ptr<ClosedSurface> s(new ClosedSurface());
  Impl& impl = *s->impl_;
  const std::filesystem::path file = modulePath();
  // Never unloaded (RTLD_NODELETE): VTK keeps singletons that are not meant to be torn down
  // and set up again within one process.
  impl.library = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!impl.library)
    throw std::runtime_error(fmt::format("cannot load the STL module {} (it is built beside the undex executable): {}",
                                         file.string(), dlerror()));
  using Entry = const UndexStlModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(impl.library, UNDEX_STL_MODULE_SYMBOL));
  impl.module = entry ? entry() : nullptr;
  if (!impl.module || impl.module->version != UNDEX_STL_MODULE_VERSION)
    throw std::runtime_error(fmt::format("{} is not an STL module of this undex (version {} expected)", file.string(),
                                         UNDEX_STL_MODULE_VERSION));
  char message[512] = "";
  const int status =
      impl.module->read(path.c_str(), &impl.mesh, &s->volume_, s->bounds_.data(), &s->triangles_, message, sizeof message);
  if (status == UNDEX_STL_OUT_OF_MEMORY) throw std::bad_alloc();
  if (status != UNDEX_STL_OK) throw std::runtime_error(message);
  return s;
}

double ClosedSurface::signedDistance(const double x[3]) const { return impl_->module->signed_distance(impl_->mesh, x); }

}  // namespace undex
