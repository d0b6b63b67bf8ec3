// Opening untrusted input files. Only regular files are read: a FIFO would block the open
// (or the read) forever and a device such as /dev/zero never ends, so both are refused by
// stat before opening and again on the opened descriptor (the file may be swapped between
// the two). Reading stops at a byte limit that is checked while reading, not only against
// the size stat reports (which is 0 for /proc files), so memory is bounded by the limit.
#pragma once
#include <istream>
#include <memory>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

namespace scaffold::core {

// An input that cannot be read as asked; what() is "PATH: problem".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "64 MiB", "1 GiB", "512 bytes": for messages about limits.
std::string describeBytes(std::size_t bytes);

// What a path is when it is not a regular file ("a folder", "a FIFO (named pipe)", ...),
// from the mode bits of stat; empty for a regular file.
std::string describeFileType(unsigned mode);

// A read-only stream buffer over a file descriptor that yields end of input once max_bytes
// have been read (exceeded() then tells the two apart) or when a read fails (error()).
class LimitedFdBuf : public std::streambuf {
 public:
  LimitedFdBuf(int fd, std::size_t max_bytes);  // takes ownership of fd
  ~LimitedFdBuf() override;
  LimitedFdBuf(const LimitedFdBuf&) = delete;
  LimitedFdBuf& operator=(const LimitedFdBuf&) = delete;
  bool exceeded() const { return exceeded_; }
  int error() const { return error_; }  // errno of a failed read, 0 if none
  std::size_t bytesRead() const { return read_; }

 protected:
  int_type underflow() override;

 private:
  int fd_;
  std::size_t max_, read_ = 0;
  bool exceeded_ = false;
  int error_ = 0;
  std::vector<char> buf_;
};

// A regular file opened for reading, at most max_bytes long. Throws InputError:
// "PATH: cannot open file: No such file or directory", "PATH: is a folder, not a file",
// "PATH: is a FIFO (named pipe), not a regular file", "PATH: the file is larger than the
// limit of 64 MiB", ...
class InputFile {
 public:
  InputFile(const std::string& path, std::size_t max_bytes);
  std::istream& stream() { return stream_; }
  const std::string& path() const { return path_; }
  std::size_t size() const { return size_; }  // as stat reported it when opened
  // Throws InputError when reading stopped at the limit or on a read error: call it when a
  // reader meets the end of input early, and after reading.
  void checkRead() const;

 private:
  std::string path_;
  std::size_t size_ = 0, max_ = 0;
  std::unique_ptr<LimitedFdBuf> buf_;
  std::istream stream_;
};

}  // namespace scaffold::core
