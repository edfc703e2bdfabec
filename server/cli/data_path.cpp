#include "server/cli/data_path.h"

#include <filesystem>
#include <string>
#include <vector>

#include "core/home.h"

namespace locomod::cli {

CLI::Validator data_file() {
  return CLI::Validator(
      [](std::string& path) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec)) return std::string();
        const std::vector<std::string> roots = data_search_path();
        const std::string found = find_in_folders(path, roots);
        if (!found.empty()) {
          path = found;
          return std::string();
        }
        std::string searched;
        for (const std::string& r : roots) searched += (searched.empty() ? "" : ", ") + r;
        throw CLI::ValidationError(path + ": no such file here or under " + searched + " (`locomod home` lists them)");
      },
      "FILE");
}

}  // namespace locomod::cli
