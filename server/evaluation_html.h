// report.html of `locomod eval`: one self-contained page (data, script and plotting library
// inlined) made from the template in server/web/.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace locomod {

/// The pieces a report page is made of. The plotting library (uPlot, installed by `npm ci` in
/// server/web) is optional: without it `library_note` says how to get it and the page shows
/// tables only.
struct ReportAssets {
  std::string page;    // report_template.html
  std::string script;  // report.js
  std::string library_js, library_css;
  std::string library_note;
};

/// server/web under LOCOMOD_HOME.
std::string default_web_folder();

/// Reads the template and script (std::runtime_error naming the file when one is missing) and
/// the library if present.
ReportAssets load_report_assets(const std::string& web_folder);

/// The page: every {{NAME}} of the template replaced (TITLE, REPORT_DATA, REPORT_JS,
/// LIBRARY_JS, LIBRARY_CSS, LIBRARY_NOTE); "</" inside inlined text is escaped so that no
/// inlined string can close its <script> early. Throws std::runtime_error for an unknown
/// placeholder.
std::string render_report_html(const nlohmann::json& report, const ReportAssets& assets);

}  // namespace locomod
