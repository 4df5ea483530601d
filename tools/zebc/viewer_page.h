// The HTML viewer's page for `zebc view` and `zebc compile --format html`
// (docs/viewer.md): the viewer's files found and read, a compiled file or
// a JSON output turned into a view, the page assembled.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/viewer/page.h"
#include "tools/zebc/compile_run.h"

namespace zebc::driver {

// The viewer's files: under $ZEBC_VIEWER, else `viewer` beside the binary
// (the build links it to tools/viewer), else the source tree's
// tools/viewer; three.js from its node_modules (installed by
// scripts/install-deps.sh). nullopt with `error` set when one is missing.
std::optional<viewer::PageAssets> load_viewer_assets(std::string& error);

// A solved and animated file as one view of the page.
nlohmann::json compiled_view(const CompiledFile& compiled, const CompileSettings& settings);

// A `zebc compile --frames` JSON output as one view. Throws
// viewer::ViewError for a file that is not one.
nlohmann::json output_view(const std::string& path, const CompileSettings& settings);

// The page of `views`; `watch` null, or the watch server's settings.
std::string view_page(const viewer::PageAssets& assets, std::vector<nlohmann::json> views,
                      const CompileSettings& settings, const nlohmann::json& watch);

}  // namespace zebc::driver
