// report.html of `locomod eval`: one self-contained page (data, script and plotting library
// inlined) made from the template in server/evaluation/web/.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace locomod {

/// The pieces a report page is made of. The plotting library (uPlot, installed by `npm ci` in
/// server/evaluation/web) is optional: without it `library_note` says how to get it and the page shows
/// tables only.
struct ReportAssets {
  std::string page;           // report_template.html
  std::string script;         // report.js
  std::string traces_script;  // trace_plots.js: plots of recorded rollouts
  std::string library_js, library_css;
  std::string library_note;
};

/// server/evaluation/web under LOCOMOD_HOME.
std::string default_web_folder();

/// A whole file; std::runtime_error naming it when it cannot be read.
std::string read_web_file(const std::string& path);
/// "</" -> "<\/": the same text to JavaScript and JSON, but never an end tag to HTML.
std::string script_safe(const std::string& text);
std::string html_escape(const std::string& text);
/// `page` with every {{NAME}} replaced by values[NAME] (inserted as they are: escape them
/// first). Only the template is scanned, so placeholders inside values stay. Throws
/// std::runtime_error naming `what` for an unknown placeholder.
std::string fill_template(const std::string& page, const std::map<std::string, std::string>& values,
                          const std::string& what);

/// uPlot (script and style) from web_folder/node_modules, or a note saying how to install it.
struct PlotLibrary {
  std::string js, css, note;
};
PlotLibrary load_plot_library(const std::string& web_folder);

/// Reads the template and script (std::runtime_error naming the file when one is missing) and
/// the library if present.
ReportAssets load_report_assets(const std::string& web_folder);

/// The page: every {{NAME}} of the template replaced (TITLE, REPORT_DATA, REPORT_JS, TRACE_JS,
/// LIBRARY_JS, LIBRARY_CSS, LIBRARY_NOTE); "</" inside inlined text is escaped so that no
/// inlined string can close its <script> early. Throws std::runtime_error for an unknown
/// placeholder.
std::string render_report_html(const nlohmann::json& report, const ReportAssets& assets);

}  // namespace locomod
