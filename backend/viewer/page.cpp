#include "backend/viewer/page.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include <fmt/format.h>

#include "frontend/source/xml_text.h"

namespace zebc::viewer {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Text inside <script> or <style> ends at the first "</script" or "</style"
// whatever follows: such text would cut the page.
void check_inlinable(const std::string& text, const char* what) {
  const std::string l = lower(text);
  if (l.find("</script") != std::string::npos || l.find("</style") != std::string::npos)
    throw PageError(fmt::format("the viewer's {} contains `</script` or `</style`, which would end its element", what));
}

}  // namespace

std::string script_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += "<\\";
    else out += text[i];
  }
  return out;
}

std::string viewer_page(const PageAssets& assets, const nlohmann::json& data, const std::string& title) {
  check_inlinable(assets.css, "style sheet");
  check_inlinable(assets.viewer_js, "script");
  check_inlinable(assets.three_js, "three.js");
  check_inlinable(assets.orbit_controls_js, "OrbitControls.js");
  const std::array<std::pair<const char*, std::string>, 6> parts = {{{"{{TITLE}}", zebc::xml_escape(title)},
                                                                     {"{{CSS}}", assets.css},
                                                                     {"{{THREE}}", assets.three_js},
                                                                     {"{{ORBIT}}", assets.orbit_controls_js},
                                                                     {"{{DATA}}", script_json(data)},
                                                                     {"{{VIEWER}}", assets.viewer_js}}};
  std::string page;
  std::size_t from = 0;
  for (const auto& [mark, text] : parts) {
    const std::size_t at = assets.template_html.find(mark, from);
    if (at == std::string::npos)
      throw PageError(fmt::format("the viewer's template has no {} after the previous part", mark));
    page.append(assets.template_html, from, at - from);
    page += text;
    from = at + std::string_view(mark).size();
  }
  page.append(assets.template_html, from);
  return page;
}

}  // namespace zebc::viewer
