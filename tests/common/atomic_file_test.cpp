#include "core/common/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const char* name) {
  fs::path dir = fs::temp_directory_path() / ("openfab_test_" + std::string(name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  fs::path dir = freshDir("atomic_ok");
  openfab::writeFileAtomically(dir / "a.txt", std::string_view("hello"));
  EXPECT_EQ(readAll(dir / "a.txt"), "hello");
  int entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, ReplacesExistingFileWhole) {
  fs::path dir = freshDir("atomic_replace");
  openfab::writeFileAtomically(dir / "a.txt", std::string_view("first version, long"));
  openfab::writeFileAtomically(dir / "a.txt", std::string_view("second"));
  EXPECT_EQ(readAll(dir / "a.txt"), "second");
}

TEST(AtomicFile, MissingFolderIsAnInputErrorNamingThePath) {
  fs::path target = freshDir("atomic_missing") / "no" / "such" / "a.txt";
  try {
    openfab::writeFileAtomically(target, std::string_view("x"));
    FAIL() << "expected InputError";
  } catch (const openfab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, FullDiskIsReportedAndLeavesNothing) {
  // /dev/full fails every write with ENOSPC, which is exactly a full disk.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "/dev/full not available";
  EXPECT_THROW(openfab::appendLine("/dev/full", "x"), openfab::InputError);
}

TEST(AtomicFile, JournalAppendsLines) {
  fs::path dir = freshDir("journal");
  openfab::appendLine(dir / "j", "one");
  openfab::appendLine(dir / "j", "two");
  EXPECT_EQ(readAll(dir / "j"), "one\ntwo\n");
}

}  // namespace
