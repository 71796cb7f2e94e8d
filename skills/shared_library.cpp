#include "skills/shared_library.hpp"

#include <dlfcn.h>

namespace saycan::skills {

SharedLibrary::SharedLibrary(const std::filesystem::path& file) {
  // RTLD_LOCAL: every plugin exports the same entry-point names, which must not interpose.
  handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    std::string reason = why != nullptr ? why : "unknown dlopen failure";
    // dlerror starts with the path, which the caller names already.
    if (const std::string prefix = file.string() + ": "; reason.rfind(prefix, 0) == 0) reason.erase(0, prefix.size());
    throw SharedLibraryError(reason);
  }
}

SharedLibrary::~SharedLibrary() { dlclose(handle_); }

void* SharedLibrary::symbol(const char* name) const { return dlsym(handle_, name); }

}  // namespace saycan::skills
