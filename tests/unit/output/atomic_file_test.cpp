#include "openpost/output/atomic_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "scratch_dir.hpp"

namespace openpost::output {
namespace {

using test::read_text;
using test::ScratchDir;

TEST(AtomicFile, AppearsWholeOnCommit) {
  ScratchDir dir;
  const auto target = dir.path() / "trajectory.csv";
  {
    AtomicFile f(target);
    f.write("a,b\n");
    EXPECT_FALSE(std::filesystem::exists(target));  // nothing under the real name while writing
    f.write("1,2\n");
    f.commit();
  }
  EXPECT_EQ(read_text(target), "a,b\n1,2\n");
  EXPECT_EQ(dir.file_count(), 1u);  // no temporary file left behind
}

TEST(AtomicFile, AnUnfinishedFileLeavesThePreviousOneUntouched) {
  ScratchDir dir;
  const auto target = dir.path() / "summary.json";
  write_file_atomically(target, "{\"status\": \"done\"}\n");
  {
    AtomicFile f(target);
    f.write("{\"status\": ");  // an interrupted run: never committed
  }
  EXPECT_EQ(read_text(target), "{\"status\": \"done\"}\n");
  EXPECT_EQ(dir.file_count(), 1u);
}

TEST(AtomicFile, UnwritableFolderIsReportedWithThePath) {
  try {
    AtomicFile f("/no/such/folder/trajectory.csv");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/folder/"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace openpost::output
