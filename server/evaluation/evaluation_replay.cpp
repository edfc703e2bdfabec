#include "server/evaluation/evaluation_replay.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/json_fields.h"
#include "server/evaluation/evaluation_recordings.h"

namespace locomod {

namespace {

constexpr const char* kFormat = "locomod.recording";
constexpr int kVersion = 2;

/// three.module.js imports its core by a relative path, which cannot resolve from a data: URL;
/// it imports it by a name of the import map instead.
constexpr const char* kCoreImport = "'./three.core.js'";
constexpr const char* kCoreName = "three/build/three.core.js";

std::string base64(const std::string& in) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const size_t n = std::min<size_t>(3, in.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(in[i + k]) : 0);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string module_url(const std::string& code) { return "data:text/javascript;base64," + base64(code); }

/// The import map of three.js and of the page's own module on it (the ground), or "" (and a
/// note) when three.js is not installed as expected.
std::string three_import_map(const std::string& web_folder, std::string& note) {
  const std::string dir = web_folder + "/node_modules/three/";
  const std::string core = dir + "build/three.core.js", main = dir + "build/three.module.js",
                    orbit = dir + "examples/jsm/controls/OrbitControls.js";
  const std::string how = " (run `npm ci --prefix " + web_folder +
                          "`, which scripts/install-deps.sh does, then write the page again). The plots below work "
                          "without it.";
  for (const std::string& f : {core, main, orbit})
    if (!std::filesystem::is_regular_file(f)) {
      note = "No 3-D view: " + f + " is not installed" + how;
      return "";
    }
  std::string module = read_web_file(main);
  size_t replaced = 0;
  for (size_t at; (at = module.find(kCoreImport)) != std::string::npos; ++replaced)
    module.replace(at, std::string(kCoreImport).size(), std::string("'") + kCoreName + "'");
  if (replaced == 0) {
    note = "No 3-D view: " + main + " does not import " + kCoreImport + " (not three 0.187?)" + how;
    return "";
  }
  return nlohmann::json({{"imports",
                          {{"three", module_url(module)},
                           {kCoreName, module_url(read_web_file(core))},
                           {"three/addons/controls/OrbitControls.js", module_url(read_web_file(orbit))},
                           {"locomod/ground_grid.js", module_url(read_web_file(web_folder + "/ground_grid.js"))}}}})
      .dump();
}

/// An element of an array of objects, with errors naming it "field[i]".
JsonFields element(const JsonFields& f, const std::string& origin, const std::string& field, size_t i) {
  const nlohmann::json& v = f.at(field)[i];
  const std::string path = f.path(field) + "[" + std::to_string(i) + "]";
  if (!v.is_object()) throw std::runtime_error(origin + ": field '" + path + "': expected an object");
  return JsonFields(v, origin, path);
}

const nlohmann::json& array(const JsonFields& f, const std::string& field) {
  const nlohmann::json& v = f.at(field);
  if (!v.is_array()) f.fail(field, "expected an array");
  return v;
}

void check_numbers(const JsonFields& f, const std::string& field, const nlohmann::json& v, size_t n) {
  if (!v.is_array() || v.size() != n) f.fail(field, "expected " + std::to_string(n) + " numbers, got " +
                                                        (v.is_array() ? std::to_string(v.size()) : v.type_name()));
  for (size_t i = 0; i < n; ++i)
    if (!v[i].is_number()) f.fail(field + "[" + std::to_string(i) + "]", "expected a number, got " + v[i].dump());
}

void check_shapes(const JsonFields& f, const std::string& origin, const std::string& field) {
  const nlohmann::json& shapes = array(f, field);
  for (size_t i = 0; i < shapes.size(); ++i) {
    const JsonFields s = element(f, origin, field, i);
    const std::string type = s.string("type");
    if (type != "box" && type != "cylinder" && type != "sphere")
      s.fail("type", "expected box, cylinder or sphere, got '" + type + "'");
    check_numbers(s, "size", s.at("size"), 3);
    check_numbers(s, "xyz", s.at("xyz"), 3);
    check_numbers(s, "quat", s.at("quat"), 4);
  }
}

void check_strings(const JsonFields& f, const std::string& field) {
  const nlohmann::json& v = array(f, field);
  for (size_t i = 0; i < v.size(); ++i)
    if (!v[i].is_string()) f.fail(field + "[" + std::to_string(i) + "]", "expected a string");
}

void check_frame(const JsonFields& f, size_t links, size_t joints, size_t modules) {
  f.number("t");
  const nlohmann::json& poses = array(f, "poses");
  if (poses.size() != links) f.fail("poses", "expected one pose per link (" + std::to_string(links) + ")");
  for (size_t i = 0; i < links; ++i) check_numbers(f, "poses[" + std::to_string(i) + "]", poses[i], 7);
  check_numbers(f, "targets", f.at("targets"), joints);
  check_numbers(f, "positions", f.at("positions"), joints);
  const nlohmann::json& c = array(f, "contributions");
  if (c.size() != modules) f.fail("contributions", "expected one entry per module (" + std::to_string(modules) + ")");
  if (c[0].is_null()) f.fail("contributions[0]", "the base always contributes");
  for (size_t m = 0; m < modules; ++m)
    if (!c[m].is_null()) check_numbers(f, "contributions[" + std::to_string(m) + "]", c[m], joints);
}

}  // namespace

ReplayAssets load_replay_assets(const std::string& web_folder) {
  ReplayAssets a;
  a.page = read_web_file(web_folder + "/replay_template.html");
  a.script = read_web_file(web_folder + "/replay.js");
  a.traces_script = read_web_file(web_folder + "/trace_plots.js");
  a.cursor_script = read_web_file(web_folder + "/time_cursor.js");
  a.plots = load_plot_library(web_folder);
  a.three_import_map = three_import_map(web_folder, a.three_note);
  return a;
}

void check_recording(const nlohmann::json& j, const std::string& origin) {
  const JsonFields f(j, origin);
  if (f.has("version") && f.at("version") == 1 && f.has("format") && f.at("format") == kFormat)
    f.fail("version", "version 1 recordings hold no joint targets or contributions: record the rollout again");
  f.check_format(kFormat, kVersion);
  const JsonFields scene = f.object("scene");
  if (!scene.at("ground").is_boolean()) scene.fail("ground", "expected true or false");
  check_shapes(scene, origin, "bodies");
  const nlohmann::json& links = array(f, "links");
  for (size_t i = 0; i < links.size(); ++i) {
    const JsonFields l = element(f, origin, "links", i);
    l.string("name");
    check_shapes(l, origin, "shapes");
  }
  if (links.empty()) f.fail("links", "expected at least the body");
  check_strings(f, "joints");
  check_strings(f, "modules");
  const nlohmann::json& modules = f.at("modules");
  if (modules.empty() || modules[0] != "base") f.fail("modules", "expected \"base\" first");
  const nlohmann::json& frames = array(f, "frames");
  if (frames.empty()) f.fail("frames", "expected at least one frame");
  for (size_t i = 0; i < frames.size(); ++i)
    check_frame(element(f, origin, "frames", i), links.size(), f.at("joints").size(), modules.size());
}

nlohmann::json read_recording(const std::string& path) {
  nlohmann::json j = read_json_file(path, kRecordingLimits);
  check_recording(j, path);
  return j;
}

std::string render_replay_html(const nlohmann::json& recording, const std::string& title, const std::string& summary,
                               const ReplayAssets& assets) {
  const nlohmann::json data = {{"recording", recording}, {"trace", recording_trace(recording, title)}};
  return fill_template(assets.page,
                       {{"TITLE", html_escape(title)},
                        {"SUMMARY", html_escape(summary)},
                        {"REPLAY_DATA", script_safe(data.dump())},
                        {"REPLAY_JS", script_safe(assets.script)},
                        {"TRACE_JS", script_safe(assets.traces_script)},
                        {"TIME_CURSOR_JS", script_safe(assets.cursor_script)},
                        {"LIBRARY_JS", script_safe(assets.plots.js)},
                        {"LIBRARY_CSS", script_safe(assets.plots.css)},
                        {"LIBRARY_NOTE", html_escape(assets.plots.note)},
                        {"THREE_IMPORT_MAP", assets.three_import_map.empty() ? "{\"imports\": {}}" : assets.three_import_map},
                        {"THREE_NOTE", html_escape(assets.three_note)}},
                       "replay template");
}

}  // namespace locomod
