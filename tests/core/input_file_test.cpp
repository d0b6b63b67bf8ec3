#include "core/input_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace scaffold::core;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("scaffold_input_test_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string openError(const std::string& path, std::size_t max = 1 << 20) {
  try {
    InputFile f(path, max);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(InputFile, ReadsARegularFile) {
  const fs::path p = dir() / "a.txt";
  std::ofstream(p) << "hello\nworld";
  InputFile f(p.string(), 100);
  std::stringstream ss;
  ss << f.stream().rdbuf();
  EXPECT_EQ(ss.str(), "hello\nworld");
  EXPECT_EQ(f.size(), 11u);
  EXPECT_NO_THROW(f.checkRead());
}

TEST(InputFile, RefusesAFifoWithoutBlocking) {
  // Opening a FIFO for reading blocks until a writer comes: the open must not be tried.
  const fs::path p = dir() / "fifo";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  EXPECT_EQ(openError(p.string()), p.string() + ": is a FIFO (named pipe), not a regular file");
}

TEST(InputFile, RefusesDevicesAndFoldersWithTheRightWords) {
  EXPECT_EQ(openError("/dev/zero"), "/dev/zero: is a character device, not a regular file");
  EXPECT_EQ(openError("/dev/null"), "/dev/null: is a character device, not a regular file");
  EXPECT_EQ(openError(dir().string()), dir().string() + ": is a folder, not a file");
  EXPECT_EQ(openError((dir() / "missing").string()), (dir() / "missing").string() + ": cannot open file: No such file or directory");
  // An empty path named nothing (": cannot open file: ...").
  EXPECT_EQ(openError(""), "the input's path is empty (an option given as \"\", or an empty variable)");
}

TEST(InputFile, RefusesAFileOverTheLimitBeforeReading) {
  const fs::path p = dir() / "big.txt";
  std::ofstream(p) << std::string(2049, 'x');
  EXPECT_EQ(openError(p.string(), 2048), p.string() + ": the file is larger than the limit of 2 KiB (2049 bytes)");
  EXPECT_EQ(openError(p.string(), 2049), "");
}

TEST(InputFile, StopsReadingAtTheLimitWhenTheSizeWasWrong) {
  // Files in /proc report size 0 and have content: the limit holds while reading. A pipe
  // stands in for them here (through LimitedFdBuf, which InputFile reads with).
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string data(5000, 'y');
  ASSERT_EQ(::write(fds[1], data.data(), data.size()), static_cast<ssize_t>(data.size()));
  ::close(fds[1]);
  LimitedFdBuf buf(fds[0], 1000);
  std::istream in(&buf);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str().size(), 1000u);  // nothing beyond the limit is delivered
  EXPECT_TRUE(buf.exceeded());
  EXPECT_EQ(buf.error(), 0);
}

TEST(InputFile, ProcFilesAreRegularButBoundedWhileRead) {
  InputFile f("/proc/self/status", 64);
  std::stringstream ss;
  ss << f.stream().rdbuf();
  EXPECT_EQ(ss.str().size(), 64u);
  EXPECT_THROW(f.checkRead(), InputError);
}

TEST(InputFile, DescribesSizes) {
  EXPECT_EQ(describeBytes(64u << 20), "64 MiB");
  EXPECT_EQ(describeBytes(std::size_t(1) << 30), "1 GiB");
  EXPECT_EQ(describeBytes(1000), "1000 bytes");
}
