// SPDX-License-Identifier: BSD-3-Clause
// Config arguments by path or by name (io/shipped_configs.h), as the command line and the
// Python module resolve them: a file as given, a bare name in the data folder, and a message
// that says why anything else names no file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "glidetrack/io/shipped_configs.h"

using namespace glidetrack;
namespace fs = std::filesystem;

namespace {

// A data folder holding config/studies/{paper_simulation,paper_experiment}.yaml, of this test
// and process alone: ctest runs the tests of this file side by side.
struct DataFolder {
  fs::path root = fs::path(::testing::TempDir()) /
                  ("glidetrack_shipped_configs_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  DataFolder() {
    fs::remove_all(root);
    fs::create_directories(root / "config" / "studies");
    for (const char* name : {"paper_simulation", "paper_experiment"})
      std::ofstream(root / "config" / "studies" / (std::string(name) + ".yaml")) << "kind: study\n";
    std::ofstream(root / "config" / "studies" / "notes.txt") << "not a config\n";
  }
  ~DataFolder() { fs::remove_all(root); }
  std::function<fs::path()> dir() const {
    return [r = root] { return r; };
  }
};

std::string message_of(const std::string& arg, const std::function<fs::path()>& data_dir) {
  try {
    resolve_config(arg, "studies", data_dir);
  } catch (const ConfigNotFound& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ShippedConfigs, AFileIsTakenAsGivenAndABareNameIsLookedUpInTheDataFolder) {
  const DataFolder data;
  const std::string file = (data.root / "config" / "studies" / "paper_simulation.yaml").string();
  int asked = 0;
  const auto counting = [&] {
    ++asked;
    return data.root;
  };
  // Given an existing file, the data folder is not even asked.
  EXPECT_EQ(resolve_config(file, "studies", counting), file);
  EXPECT_EQ(asked, 0);
  // A bare name, with or without .yaml, is a shipped config.
  EXPECT_EQ(resolve_config("paper_simulation", "studies", counting), file);
  EXPECT_EQ(resolve_config("paper_simulation.yaml", "studies", counting), file);
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(shipped_configs(data.root, "studies"), (std::vector<std::string>{"paper_experiment", "paper_simulation"}));
  EXPECT_TRUE(shipped_configs(data.root, "vehicles").empty());
}

TEST(ShippedConfigs, AnythingElseIsRefusedSayingWhy) {
  const DataFolder data;
  EXPECT_EQ(message_of("paper_simulatoin", data.dir()),
            "'paper_simulatoin' is neither a file nor the name of a shipped studies config; did you mean "
            "'paper_simulation'? (shipped: paper_experiment paper_simulation)");
  EXPECT_EQ(message_of("zzz", data.dir()),
            "'zzz' is neither a file nor the name of a shipped studies config (shipped: paper_experiment "
            "paper_simulation)");
  EXPECT_EQ(message_of("zzz", [] { return fs::path(); }),
            "'zzz' is neither a file nor the name of a shipped studies config (no data folder found: set "
            "GLIDETRACK_DATA_DIR to share/glidetrack of an install)");
  const std::string dir = data.root.string();
  EXPECT_EQ(message_of(dir, data.dir()), "expected a file, got '" + dir + "', which is a directory");
  EXPECT_EQ(message_of(dir + "/none.yaml", data.dir()), "no such file: '" + dir + "/none.yaml'");
  EXPECT_EQ(message_of("/dev/null", data.dir()),
            "expected a file, got '/dev/null', which is not a regular file (a device or a pipe)");
}
