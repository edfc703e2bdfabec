// The dashboard page that `locomod serve` answers at GET / (server/jobs/dashboard/).
#pragma once

#include <string>

namespace locomod {

/// The whole page: dashboard.html with its script, its style and the plotting library (uPlot)
/// inlined when the server was built (cmake/embed_dashboard.cmake), so it needs no other file
/// and no network. Built without uPlot, the page says so and shows its tables only.
const std::string& dashboard_page();

}  // namespace locomod
