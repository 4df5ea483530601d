// Blender's own glTF importer reads zebc's .gltf and .glb (issue 16): the
// skeleton's 47 bones and the animation's frame range, through
// tools/blender/check_gltf.py run headless. Blender is not a dependency of
// the project: without it the test is skipped with a message.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../support/process.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;

TEST(BlenderGltf, ImportsTheSkeletonAndTheFrameRange) {
  if (std::system("blender --version >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "Blender is not installed (Debian: apt-get install blender): its glTF importer is not checked";
  fs::current_path(ZEBC_SOURCE_DIR);
  const fs::path dir = fs::temp_directory_path() / fmt::format("zebc-blender-{}", ::getpid());
  fs::create_directories(dir);
  for (const char* format : {"gltf", "glb"}) {
    const fs::path file = dir / (std::string("immeuble.") + format);
    const RunResult c = run_zebc({"compile", "--stdlib", "stdlib", "examples/immeuble.zbd", "--format", format, "-o", file}, 300);
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const fs::path log = dir / "blender.log";
    const int code = std::system(fmt::format("timeout 300 blender -b --factory-startup --python tools/blender/check_gltf.py -- {} "
                                             ">{} 2>&1",
                                             shell_quote(file.string()), shell_quote(log.string()))
                                     .c_str());
    const std::string out = read_file(log);
    EXPECT_EQ(code, 0) << out;
    EXPECT_NE(out.find("BONES 47\n"), std::string::npos) << out;
    // [IMMEUBLE]: 0.6 s at 25 frames per second, frames 0 to 15.
    EXPECT_NE(out.find("ACTION immeuble"), std::string::npos) << out;
    EXPECT_NE(out.find(" FRAMES 0 15\n"), std::string::npos) << out;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace zebc::testing
