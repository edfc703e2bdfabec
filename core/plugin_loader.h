// Opening the library of a behaviour plugin and checking its descriptor against the ABI.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "core/plugin_api.h"

namespace locomod {

/// Why a plugin library could not be used; the message names the file.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An open plugin library and the descriptor its entry point returned. The descriptor points
/// into the library, so it is valid exactly as long as this object lives (move-only).
class PluginLibrary {
 public:
  /// dlopens `path`, calls its entry point and validates the descriptor; throws PluginLoadError.
  static PluginLibrary open(const std::string& path);

  const LocomodPlugin& descriptor() const { return *descriptor_; }
  const std::string& file() const { return file_; }

 private:
  struct Closer {
    void operator()(void* handle) const;
  };
  PluginLibrary(std::unique_ptr<void, Closer> handle, const LocomodPlugin* descriptor,
                std::string file);

  std::unique_ptr<void, Closer> handle_;
  const LocomodPlugin* descriptor_;
  std::string file_;
};

/// Checks a descriptor against the ABI: its version and name. What it must provide depends on
/// its manifest, which the registry checks. Returns an empty string when it is usable, else
/// what is wrong with it.
std::string descriptor_problem(const LocomodPlugin& plugin);

}  // namespace locomod
