#include "comm/DurableFile.hpp"

#include "comm/Checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <thread>

namespace csm::comm {
namespace {

namespace fs = std::filesystem;

/// fsync of a file or folder: data and metadata reach the disk before the call returns.
void sync_path(const fs::path& target, int flags, const char* what) {
  const int fd = ::open(target.c_str(), flags);
  if (fd < 0)
    throw CheckpointError(std::string("cannot open ") + what + " " + target.string() +
                          " to fsync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0)
    throw CheckpointError(std::string("cannot fsync ") + what + " " + target.string() + ": " +
                          std::strerror(error));
}

fs::path folder_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

}  // namespace

double pause_in_checkpoint() {
  const char* text = std::getenv("CSM_PAUSE_IN_CHECKPOINT");
  if (!text || !*text) return 0.0;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(seconds >= 0.0))
    throw CheckpointError(std::string("CSM_PAUSE_IN_CHECKPOINT='") + text +
                          "' is not a number of seconds >= 0");
  return seconds;
}

void publish_durably(const fs::path& tmp, const fs::path& path) {
  sync_path(tmp, O_RDONLY, "checkpoint");
  std::this_thread::sleep_for(std::chrono::duration<double>(pause_in_checkpoint()));
  std::error_code failure;
  fs::rename(tmp, path, failure);
  if (failure)
    throw CheckpointError("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                          failure.message());
  sync_path(folder_of(path), O_RDONLY | O_DIRECTORY, "folder");
}

void reserve_bytes(const fs::path& file, std::uintmax_t bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw CheckpointError("cannot create " + file.string() + ": " + std::strerror(errno));
  const int rc = ::posix_fallocate(fd, 0, static_cast<off_t>(bytes));
  ::close(fd);
  if (rc != 0) {
    std::error_code ignored;
    fs::remove(file, ignored);
    throw CheckpointError("cannot reserve the " + std::to_string(bytes) + " bytes checkpoint " +
                          file.string() + " needs: " + std::strerror(rc) + " (" +
                          std::to_string(free_bytes_beside(file)) + " bytes free there)");
  }
}

std::uintmax_t free_bytes_beside(const fs::path& path) {
  std::error_code failure;
  const fs::space_info space = fs::space(folder_of(path), failure);
  return failure ? std::numeric_limits<std::uintmax_t>::max() : space.available;
}

}  // namespace csm::comm
