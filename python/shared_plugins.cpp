#include "python/shared_plugins.h"

namespace locomod::python {

const std::shared_ptr<const PluginRegistry>& shared_plugins() {
  static const std::shared_ptr<const PluginRegistry> plugins =
      std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  return plugins;
}

}  // namespace locomod::python
