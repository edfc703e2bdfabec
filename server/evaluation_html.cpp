#include "server/evaluation_html.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/home.h"

namespace locomod {

namespace {

constexpr const char* kLibraryJs = "node_modules/uplot/dist/uPlot.iife.min.js";
constexpr const char* kLibraryCss = "node_modules/uplot/dist/uPlot.min.css";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// "</" -> "<\/": the same text to JavaScript and JSON, but never an end tag to HTML.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string default_web_folder() { return locomod_home() + "/server/web"; }

ReportAssets load_report_assets(const std::string& web_folder) {
  ReportAssets a;
  a.page = read_text(web_folder + "/report_template.html");
  a.script = read_text(web_folder + "/report.js");
  const std::string js = web_folder + "/" + kLibraryJs, css = web_folder + "/" + kLibraryCss;
  if (std::filesystem::is_regular_file(js) && std::filesystem::is_regular_file(css)) {
    a.library_js = read_text(js);
    a.library_css = read_text(css);
  } else {
    a.library_note = "No plots: the plotting library " + js + " is not installed (run `npm ci --prefix " + web_folder +
                     "`, which scripts/install-deps.sh does, then evaluate again). The tables below are complete.";
  }
  return a;
}

std::string render_report_html(const nlohmann::json& report, const ReportAssets& assets) {
  const std::map<std::string, std::string> values = {{"TITLE", html_escape(report["plan"]["name"].get<std::string>())},
                                                     {"REPORT_DATA", script_safe(report.dump())},
                                                     {"REPORT_JS", script_safe(assets.script)},
                                                     {"LIBRARY_JS", script_safe(assets.library_js)},
                                                     {"LIBRARY_CSS", script_safe(assets.library_css)},
                                                     {"LIBRARY_NOTE", html_escape(assets.library_note)}};
  std::string out;
  size_t at = 0;
  // Only the template is scanned, so placeholders inside inlined text stay as they are.
  for (size_t open; (open = assets.page.find("{{", at)) != std::string::npos;) {
    const size_t close = assets.page.find("}}", open);
    if (close == std::string::npos) break;
    const std::string name = assets.page.substr(open + 2, close - open - 2);
    const auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error("report template: unknown placeholder {{" + name + "}}");
    out.append(assets.page, at, open - at);
    out += it->second;
    at = close + 2;
  }
  out.append(assets.page, at, std::string::npos);
  return out;
}

}  // namespace locomod
