#pragma once
// The page of `columba view`: one self-contained HTML file (style, script and data inlined) that
// opens from file:// with no network. Its template, style sheet and bundled script (three.js and
// the page's own code, apps/viewer/) are data files at <prefix>/share/columba/viewer, found
// relative to the columba executable (the build tree and an install alike).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::cli {

// The page's JSON as the text of a <script type="application/json"> element: every '<', '>'
// and '&' written as a \u escape, so no name or description can end the element or open a tag.
std::string json_for_script_element(const nlohmann::json& data);

// The page for view_page_data(records, title) (view/page_data.hpp).
std::string render_view_page(const std::vector<nlohmann::json>& records, const std::string& title);

// Writes render_view_page() to `file`.
void write_view_page(const std::vector<nlohmann::json>& records, const std::string& title,
                     const std::filesystem::path& file);

}  // namespace columba::cli
