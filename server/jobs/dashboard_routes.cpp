#include "server/jobs/dashboard_page.h"
#include "server/jobs/http_routes.h"

namespace locomod::http {

void add_dashboard_routes(httplib::Server& s) {
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    // Everything the page runs is inline, and it talks to this server only: say so to the
    // browser, which then refuses any other origin even if a page bug asked for one. A report or
    // a replay is shown in a frame of a blob: the page made from this server's answer, which runs
    // under this policy; the replay's three.js modules are data: URLs of its import map.
    res.set_header("Content-Security-Policy",
                   "default-src 'none'; script-src 'unsafe-inline' data:; style-src 'unsafe-inline'; "
                   "img-src 'self' data: blob:; frame-src blob:; connect-src 'self'; base-uri 'none'; form-action 'none'");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_content(dashboard_page(), "text/html; charset=utf-8");
  });
}

}  // namespace locomod::http
