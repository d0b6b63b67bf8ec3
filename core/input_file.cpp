#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace scaffold::core {

std::string describeBytes(std::size_t b) {
  constexpr std::size_t KiB = 1024, MiB = KiB * 1024, GiB = MiB * 1024;
  if (b >= GiB && b % GiB == 0) return std::to_string(b / GiB) + " GiB";
  if (b >= MiB && b % MiB == 0) return std::to_string(b / MiB) + " MiB";
  if (b >= KiB && b % KiB == 0) return std::to_string(b / KiB) + " KiB";
  return std::to_string(b) + " bytes";
}

std::string describeFileType(unsigned mode) {
  switch (mode & S_IFMT) {
    case S_IFREG: return "";
    case S_IFDIR: return "a folder";
    case S_IFIFO: return "a FIFO (named pipe)";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFSOCK: return "a socket";
    case S_IFLNK: return "a symbolic link";
    default: return "not a regular file";
  }
}

LimitedFdBuf::LimitedFdBuf(int fd, std::size_t max_bytes) : fd_(fd), max_(max_bytes), buf_(256 * 1024) {
  setg(buf_.data(), buf_.data(), buf_.data());
}

LimitedFdBuf::~LimitedFdBuf() {
  if (fd_ >= 0) ::close(fd_);
}

LimitedFdBuf::int_type LimitedFdBuf::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  if (exceeded_ || error_ || fd_ < 0) return traits_type::eof();
  // Read at most one byte past the limit: enough to know the file is longer.
  const std::size_t room = max_ + 1 - std::min(read_, max_ + 1);
  const std::size_t want = std::min(buf_.size(), room);
  if (want == 0) {
    exceeded_ = true;
    return traits_type::eof();
  }
  ssize_t n;
  do n = ::read(fd_, buf_.data(), want);
  while (n < 0 && errno == EINTR);
  if (n < 0) {
    error_ = errno;
    return traits_type::eof();
  }
  if (n == 0) return traits_type::eof();
  read_ += static_cast<std::size_t>(n);
  std::size_t keep = static_cast<std::size_t>(n);
  if (read_ > max_) {
    exceeded_ = true;
    keep -= read_ - max_;  // deliver nothing beyond the limit
    if (keep == 0) return traits_type::eof();
  }
  setg(buf_.data(), buf_.data(), buf_.data() + keep);
  return traits_type::to_int_type(*gptr());
}

InputFile::InputFile(const std::string& path, std::size_t max_bytes) : path_(path), max_(max_bytes), stream_(nullptr) {
  struct stat st {};
  if (path.empty()) throw InputError("the input's path is empty (an option given as \"\", or an empty variable)");
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  auto refuseType = [&](unsigned mode) {
    const std::string what = describeFileType(mode);
    if (what.empty()) return;
    if ((mode & S_IFMT) == S_IFDIR) throw InputError(path + ": is a folder, not a file");
    throw InputError(path + ": is " + what + ", not a regular file");
  };
  refuseType(st.st_mode);
  // O_NONBLOCK: should a FIFO replace the file after the stat, the open does not block
  // (fstat below then refuses it).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  buf_ = std::make_unique<LimitedFdBuf>(fd, max_bytes);
  if (::fstat(fd, &st) != 0) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  refuseType(st.st_mode);
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > max_bytes)
    throw InputError(path + ": the file is larger than the limit of " + describeBytes(max_bytes) + " (" +
                     std::to_string(size_) + " bytes)");
  stream_.rdbuf(buf_.get());
}

void InputFile::checkRead() const {
  if (buf_->exceeded())
    throw InputError(path_ + ": the file is larger than the limit of " + describeBytes(max_));
  if (buf_->error()) throw InputError(path_ + ": cannot read file: " + std::strerror(buf_->error()));
}

}  // namespace scaffold::core
