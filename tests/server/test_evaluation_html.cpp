#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "server/evaluation/evaluation_html.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

nlohmann::json tiny_report() { return {{"plan", {{"name", "a<b>"}}}, {"rollouts", {{{"failure", "</script><p>"}}}}}; }

}  // namespace

TEST_CASE("the page inlines data, script and library, and no inlined text closes a script") {
  ReportAssets a;
  a.page =
      "<title>{{TITLE}}</title><style>{{LIBRARY_CSS}}</style><script>{{LIBRARY_JS}}</script>"
      "<script>{{REPORT_DATA}}</script><script>{{REPORT_JS}}</script><p>{{LIBRARY_NOTE}}</p>";
  a.script = "draw('{{TITLE}}')";
  a.library_js = "var uPlot = 1;";
  a.library_css = ".u{}";
  const std::string html = render_report_html(tiny_report(), a);
  CHECK_THAT(html, Catch::Contains("<title>a&lt;b&gt;</title>"));
  CHECK_THAT(html, Catch::Contains("var uPlot = 1;") && Catch::Contains(".u{}"));
  CHECK_THAT(html, Catch::Contains("draw('{{TITLE}}')"));  // placeholders are only read from the template
  CHECK_THAT(html, Catch::Contains("<\\/script><p>"));
  const auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count(html, "</script") == count(a.page, "</script"));
  a.page += "{{NOPE}}";
  CHECK_THROWS_WITH(render_report_html(tiny_report(), a), Catch::Contains("{{NOPE}}"));
}

TEST_CASE("without the plotting library the assets say how to get it") {
  test::TempDir dir("html");
  std::ofstream(dir.path() + "/report_template.html") << "{{LIBRARY_NOTE}}";
  std::ofstream(dir.path() + "/report.js") << "";
  std::ofstream(dir.path() + "/trace_plots.js") << "";
  const ReportAssets a = load_report_assets(dir.path());
  CHECK(a.library_js.empty());
  CHECK_THAT(a.library_note, Catch::Contains("npm ci"));
  CHECK_THAT(render_report_html(tiny_report(), a), Catch::Contains("npm ci"));
  CHECK_THROWS_WITH(load_report_assets(dir.path() + "/none"), Catch::Contains("report_template.html"));
}

TEST_CASE("the shipped template renders with the shipped script") {
  const ReportAssets a = load_report_assets(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/server/evaluation/web");
  const std::string html = render_report_html(tiny_report(), a);
  CHECK_THAT(html, Catch::Contains("id=\"report-data\""));
  for (const char* name : {"{{TITLE}}", "{{REPORT_DATA}}", "{{REPORT_JS}}", "{{LIBRARY_JS}}", "{{LIBRARY_CSS}}"})
    CHECK(html.find(name) == std::string::npos);
  if (a.library_js.empty()) WARN("uPlot not installed in server/evaluation/web (npm ci): page without plots");
}
