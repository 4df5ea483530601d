// The viewer's page (docs/viewer.md): one self-contained HTML file, its
// script, style, three.js and data inlined, so that it opens offline from
// file:// and fetches nothing.
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace zebc::viewer {

// The page's parts, as read from tools/viewer (page/ and three.js from npm).
struct PageAssets {
  std::string template_html;  // with {{TITLE}} {{CSS}} {{THREE}} {{ORBIT}} {{DATA}} {{VIEWER}}, once each
  std::string css, viewer_js, three_js, orbit_controls_js;
};

// Assets that cannot make a page: a placeholder missing, or a script that
// would close its own <script> element.
struct PageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string viewer_page(const PageAssets& assets, const nlohmann::json& data, const std::string& title);

// The data as it goes inside <script type="application/json">: compact
// JSON with "</" written "<\/", which JSON reads back the same.
std::string script_json(const nlohmann::json& data);

}  // namespace zebc::viewer
