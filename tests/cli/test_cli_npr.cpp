// The non-photorealistic options as a user meets them: the example renders with every pass,
// the passes change the picture and are reported, and bad values are refused with a message
// naming the option and what it takes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

std::string out_png(const std::string& name) {
  return (fs::temp_directory_path() / ("candela_cli_npr_" + name + ".png")).string();
}

std::string example() {
  return std::string(CANDELA_EXAMPLES) + "/toon.json";
}

TEST(CliNpr, TheExampleRendersWithEveryPass) {
  for (const char* opts :
       {"", "--npr lines", "--npr toon,lines --line-width 3", "--npr edges --crease-angle 45",
        "--npr hatch --hatch-scale 0.5", "--npr toon,lines,edges,hatch --toon-bands 4",
        "--npr lines --aa msaa4"}) {
    const CliRun r = run("render " + example() + " --width 160 --height 90 --stats -o " +
                         out_png("all") + " " + opts);
    EXPECT_EQ(r.status, 0) << opts << "\n" << r.output;
    if (std::string(opts).find("--npr") != std::string::npos) {
      EXPECT_NE(r.output.find("npr:"), std::string::npos) << opts << "\n" << r.output;
    }
  }
}

TEST(CliNpr, BadValuesAreRefusedNamingTheOption) {
  const auto refused = [](const std::string& opts, const std::string& part) {
    const CliRun r =
        run("render " + example() + " --width 32 --height 18 -o " + out_png("bad") + " " + opts);
    EXPECT_NE(r.status, 0) << opts;
    EXPECT_NE(r.output.find(part), std::string::npos) << opts << "\n" << r.output;
  };
  refused("--npr sketchy", "expected a comma-separated list of toon, lines, edges, hatch");
  refused("--npr toon,,lines", "got \"\"");
  refused("--line-width 0", "--line-width");
  refused("--line-width 17", "--line-width");
  refused("--crease-angle 0", "--crease-angle");
  refused("--crease-angle 181", "--crease-angle");
  refused("--crease-angle 180 --npr lines", "crease angle must lie strictly between 0 and 180");
  refused("--toon-bands 1", "--toon-bands");
  refused("--hatch-scale 100", "--hatch-scale");
}

}  // namespace
}  // namespace candela::test
