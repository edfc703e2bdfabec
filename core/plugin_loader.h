// Opening the library of a behaviour plugin and checking its descriptor against the ABI.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "core/plugin_api.h"
#include "core/plugin_code.h"

namespace locomod {

/// Why a plugin library could not be used; the message names the file.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An open plugin library and the code its entry point described (ABI 5, or ABI 4 translated).
/// The code points into the library, so it is valid exactly as long as this object lives
/// (move-only; moving keeps its address).
class PluginLibrary {
 public:
  /// dlopens `path`, calls its entry point and validates the descriptor; throws PluginLoadError.
  static PluginLibrary open(const std::string& path);

  const PluginCode& code() const { return *code_; }
  const std::string& file() const { return file_; }

 private:
  struct Closer {
    void operator()(void* handle) const;
  };
  PluginLibrary(std::unique_ptr<void, Closer> handle, std::unique_ptr<const PluginCode> code, std::string file);

  std::unique_ptr<void, Closer> handle_;
  std::unique_ptr<const PluginCode> code_;
  std::string file_;
};

/// Checks a descriptor against the ABI: its version (5, or 4, whose layout is read instead),
/// struct_size and name. What it must provide depends on its manifest, which the registry
/// checks. Returns an empty string when it is usable, else what is wrong with it.
std::string descriptor_problem(const LocomodPlugin& plugin);

/// The code of a descriptor descriptor_problem() accepts.
PluginCode code_of(const LocomodPlugin& plugin);

}  // namespace locomod
