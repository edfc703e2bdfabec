#include <catch2/catch.hpp>

#include <httplib.h>

#include <thread>

#include "server/jobs/dashboard_page.h"
#include "api_test_support.h"
#include "server/jobs/http_api.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

struct Fixture {
  Fixture() : dir("dashboard"), service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
              api(service, "t0ken") {
    REQUIRE(test::eventually([&] { return bool(httplib::Client("127.0.0.1", port).Get("/")); }));
  }
  test::TempDir dir;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
};

}  // namespace

TEST_CASE("dashboard routes: GET / answers the page without the token, and only that route does", "[dashboard_routes]") {
  Fixture f;
  httplib::Client c("127.0.0.1", f.port);
  const auto page = c.Get("/");
  REQUIRE(page->status == 200);
  CHECK(page->get_header_value("Content-Type") == "text/html; charset=utf-8");
  CHECK(page->body == dashboard_page());
  const std::string policy = page->get_header_value("Content-Security-Policy");
  CHECK(policy.find("connect-src 'self'") != std::string::npos);
  // Scripts of the page itself only: inline, or data: (a replay's modules), never a URL.
  CHECK(policy.find("script-src 'unsafe-inline' data:;") != std::string::npos);
  CHECK(c.Head("/")->status == 200);
  // Everything else, data or not, stays behind the token.
  for (const char* path : {"/jobs", "/health", "/plugins", "/workers", "/index.html", "//"})
    CHECK(c.Get(path)->status == 401);
  CHECK(c.Post("/", "{}", "application/json")->status == 401);
}

TEST_CASE("dashboard routes: the page carries its script and the plotting library, and loads nothing", "[dashboard_routes]") {
  const std::string& page = dashboard_page();
  CHECK(page.find("{{") == std::string::npos);  // every placeholder filled
  CHECK(page.find("locomod dashboard") != std::string::npos);
  CHECK(page.find("getReader()") != std::string::npos);  // the event stream read by fetch
  // No file or script from anywhere: nothing names a source to load.
  CHECK(page.find("<script src") == std::string::npos);
  // The one <link> is the icon, inline (data:), so that the browser asks for no /favicon.ico.
  const size_t link = page.find("<link");
  REQUIRE(link != std::string::npos);
  CHECK(page.compare(link, 33, R"(<link rel="icon" href="data:image)") == 0);
  CHECK(page.find("<link", link + 1) == std::string::npos);
  CHECK(page.find("@import") == std::string::npos);
  // The library, inlined when it was installed at build time, or the note that says it was not.
  CHECK((page.find("uPlot") != std::string::npos || page.find("No plots:") != std::string::npos));
  // Inlined text cannot end its <script> early: the page's two scripts end where they should.
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = page.find(what); at != std::string::npos; at = page.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<script>") == 2);
  CHECK(count("</script") == 2);
}
