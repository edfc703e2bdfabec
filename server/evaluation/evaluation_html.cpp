#include "server/evaluation/evaluation_html.h"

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

}  // namespace

std::string default_web_folder() {
  // Installed, the pages lie in share/locomod/web; in a source tree, beside this code.
  const std::string installed = locomod_home() + "/web";
  return std::filesystem::is_directory(installed) ? installed : locomod_home() + "/server/evaluation/web";
}

std::string read_web_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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

std::string fill_template(const std::string& page, const std::map<std::string, std::string>& values,
                          const std::string& what) {
  std::string out;
  size_t at = 0;
  for (size_t open; (open = page.find("{{", at)) != std::string::npos;) {
    const size_t close = page.find("}}", open);
    if (close == std::string::npos) break;
    const std::string name = page.substr(open + 2, close - open - 2);
    const auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error(what + ": unknown placeholder {{" + name + "}}");
    out.append(page, at, open - at);
    out += it->second;
    at = close + 2;
  }
  out.append(page, at, std::string::npos);
  return out;
}

PlotLibrary load_plot_library(const std::string& web_folder) {
  PlotLibrary p;
  const std::string js = web_folder + "/" + kLibraryJs, css = web_folder + "/" + kLibraryCss;
  if (std::filesystem::is_regular_file(js) && std::filesystem::is_regular_file(css)) {
    p.js = read_web_file(js);
    p.css = read_web_file(css);
  } else {
    p.note = "No plots: the plotting library " + js + " is not installed (run `npm ci --prefix " + web_folder +
             "`, which scripts/install-deps.sh does, then run this command again).";
  }
  return p;
}

ReportAssets load_report_assets(const std::string& web_folder) {
  ReportAssets a;
  a.page = read_web_file(web_folder + "/report_template.html");
  a.script = read_web_file(web_folder + "/report.js");
  a.traces_script = read_web_file(web_folder + "/trace_plots.js");
  PlotLibrary plots = load_plot_library(web_folder);
  a.library_js = std::move(plots.js);
  a.library_css = std::move(plots.css);
  if (!plots.note.empty()) a.library_note = plots.note + " The tables below are complete.";
  return a;
}

std::string render_report_html(const nlohmann::json& report, const ReportAssets& assets) {
  return fill_template(assets.page,
                       {{"TITLE", html_escape(report["plan"]["name"].get<std::string>())},
                        {"REPORT_DATA", script_safe(report.dump())},
                        {"REPORT_JS", script_safe(assets.script)},
                        {"TRACE_JS", script_safe(assets.traces_script)},
                        {"LIBRARY_JS", script_safe(assets.library_js)},
                        {"LIBRARY_CSS", script_safe(assets.library_css)},
                        {"LIBRARY_NOTE", html_escape(assets.library_note)}},
                       "report template");
}

}  // namespace locomod
