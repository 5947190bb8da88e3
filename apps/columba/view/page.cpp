#include "view/page.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cctype>

#include "columba/error.hpp"
#include "columba/internal/text_file.hpp"
#include "view/page_data.hpp"

namespace columba::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTemplate = "viewer.html";

// <prefix>/bin/columba finds <prefix>/share/columba/viewer; an executable elsewhere (a test
// program) finds the install's.
fs::path assets_folder() {
  const fs::path exe(boost::dll::program_location().string());
  const fs::path beside = (exe.parent_path() / COLUMBA_VIEWER_FROM_BIN).lexically_normal();
  std::error_code ec;
  if (fs::is_regular_file(beside / kTemplate, ec)) return beside;
  const fs::path installed(COLUMBA_VIEWER_INSTALL_DIR);
  if (fs::is_regular_file(installed / kTemplate, ec)) return installed;
  throw Error("the viewer page is not built: no " + std::string(kTemplate) + " in " +
              beside.string() + " nor " + installed.string() +
              "; `./make.sh build` installs three.js (npm ci in apps/viewer) and bundles the page");
}

bool contains_closing_tag(const std::string& text, const std::string& tag) {
  const std::string needle = "</" + tag;
  const auto it = std::search(text.begin(), text.end(), needle.begin(), needle.end(),
                              [](char a, char b) { return std::tolower(a) == std::tolower(b); });
  return it != text.end();
}

// An asset inlined into a <style> or <script> element must not close it early.
std::string inlinable(const fs::path& file, const std::string& element) {
  std::string text = read_text(file);
  if (contains_closing_tag(text, element))
    throw Error(file.string() + " holds \"</" + element + "\", which would end the page's <" +
                element + "> element");
  return text;
}

// The template with each marker replaced by its text, in one pass: inserted text is never
// searched for markers.
std::string fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& parts,
                 const fs::path& source) {
  std::string out;
  std::size_t at = 0;
  for (const auto& [marker, text] : parts) {
    const std::size_t found = page.find(marker, at);
    if (found == std::string::npos)
      throw Error(source.string() + ": no marker " + marker +
                  " (in the order style, data, script)");
    out.append(page, at, found - at).append(text);
    at = found + marker.size();
  }
  return out.append(page, at, std::string::npos);
}

}  // namespace

std::string json_for_script_element(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render_view_page(const std::vector<nlohmann::json>& records, const std::string& title) {
  const fs::path folder = assets_folder();
  const fs::path page = folder / kTemplate;
  return fill(read_text(page),
              {{"/*@COLUMBA_STYLE@*/", inlinable(folder / "viewer.css", "style")},
               {"/*@COLUMBA_DATA@*/", json_for_script_element(view_page_data(records, title))},
               {"/*@COLUMBA_SCRIPT@*/", inlinable(folder / "viewer.bundle.js", "script")}},
              page);
}

void write_view_page(const std::vector<nlohmann::json>& records, const std::string& title,
                     const fs::path& file) {
  write_text(file, render_view_page(records, title));
}

}  // namespace columba::cli
