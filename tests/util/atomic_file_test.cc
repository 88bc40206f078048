#include "gaitkit/util/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gaitkit/util/error.h"
#include "camera/temp_dir.h"

namespace gaitkit {
namespace {

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFileTest, WritesRefusesOverwriteAndLeavesNoTemporary) {
  const auto dir = gaitkit::testing::TempDir("atomic_test");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.json";
  WriteFileAtomically(path, "first", /*overwrite=*/false);
  EXPECT_EQ(Read(path), "first");
  EXPECT_THROW(WriteFileAtomically(path, "second", /*overwrite=*/false), Error);
  EXPECT_EQ(Read(path), "first");
  WriteFileAtomically(path, "second", /*overwrite=*/true);
  EXPECT_EQ(Read(path), "second");
  // A folder that does not exist: an error, and nothing written anywhere.
  EXPECT_THROW(WriteFileAtomically(dir / "no" / "such.json", "x", false), Error);
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    entries += !entry.is_directory();
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaitkit
