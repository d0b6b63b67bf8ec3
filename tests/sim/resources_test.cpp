// The shipped files are found from the binary or the source tree, not the working directory:
// the window and the command line are started from anywhere.
#include "sim/resources.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using namespace scaffold;

namespace {
// Runs the test body in another folder, and goes back.
struct Elsewhere {
  fs::path before = fs::current_path();
  explicit Elsewhere(const fs::path& p) { fs::current_path(p); }
  ~Elsewhere() { fs::current_path(before); }
};
}  // namespace

TEST(Resources, FoundFromAnyFolder) {
  const Elsewhere away(fs::temp_directory_path());
  const std::string track = sim::findResource("resources/tracks/paper.json");
  ASSERT_FALSE(track.empty());
  EXPECT_TRUE(fs::path(track).is_absolute());
  EXPECT_TRUE(fs::is_regular_file(track));
  EXPECT_EQ(sim::defaultTrackPath(), track);
  EXPECT_EQ(sim::resourcePath("resources/tracks/paper.json"), track);
}

TEST(Resources, AMissingFileIsNamedAsGiven) {
  EXPECT_EQ(sim::findResource("resources/tracks/no-such-track.json"), "");
  EXPECT_EQ(sim::resourcePath("resources/tracks/no-such-track.json"), "resources/tracks/no-such-track.json");
  EXPECT_EQ(sim::findResource("resources/tracks"), "");  // a folder is not a file
}
