// A shared library opened with dlopen and closed with dlclose when the last owner lets go.
// Code and data from it (a skill's vtable, a string literal) are valid only while it is open,
// so whatever holds such objects holds a shared_ptr to their library too.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace saycan::skills {

class SharedLibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SharedLibrary {
 public:
  // Resolves every undefined symbol now (RTLD_NOW), so a plugin built against other code fails
  // here, with the loader's reason, rather than in the middle of a skill. Throws
  // SharedLibraryError with dlerror's message.
  explicit SharedLibrary(const std::filesystem::path& file);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The address of an exported symbol, or nullptr when the library does not export it.
  void* symbol(const char* name) const;

 private:
  void* handle_;
};

}  // namespace saycan::skills
