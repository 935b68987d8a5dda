#include "cubsim/nn/model_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace cubsim::nn {

namespace {

constexpr char kMagic[8] = {'C', 'S', 'N', 'N', 'M', 'O', 'D', 'L'};
constexpr size_t kHeaderSize = sizeof(kMagic) + sizeof(uint32_t) + 2 * sizeof(uint64_t);

template <typename T>
void append(std::vector<uint8_t>& out, const T& value) {
  const auto* p = reinterpret_cast<const uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
T read_at(const std::vector<uint8_t>& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

std::string system_error(const std::filesystem::path& path, const std::string& what) {
  return path.string() + ": " + what + ": " + std::strerror(errno);
}

void write_all(int fd, const std::vector<uint8_t>& bytes, const std::filesystem::path& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ModelFileError(system_error(path, "cannot write the model file"));
    done += static_cast<size_t>(n);
  }
}

void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // the rename already happened; a folder we cannot open is not fatal
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

uint64_t fnv1a64(const std::vector<uint8_t>& bytes) {
  uint64_t hash = 0xcbf29ce484222325ULL;
  for (uint8_t b : bytes) hash = (hash ^ b) * 0x100000001b3ULL;
  return hash;
}

void write_model_file(const std::filesystem::path& path, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> bytes(kMagic, kMagic + sizeof(kMagic));
  append(bytes, kModelFileVersion);
  append(bytes, static_cast<uint64_t>(payload.size()));
  append(bytes, fnv1a64(payload));
  bytes.insert(bytes.end(), payload.begin(), payload.end());

  // The temporary file sits beside the target so that rename stays within one file system.
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ModelFileError(system_error(temporary, "cannot create the model file"));
  try {
    write_all(fd, bytes, temporary);
    if (::fsync(fd) != 0)
      throw ModelFileError(system_error(temporary, "cannot flush the model file"));
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string message = system_error(path, "cannot replace the model file");
    ::unlink(temporary.c_str());
    throw ModelFileError(message);
  }
  sync_folder(path.parent_path());
}

std::vector<uint8_t> read_model_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path.string() + ": cannot open the model file (does it exist?)");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw ModelFileError(path.string() + ": not a cubsim model file (no CSNNMODL header)");
  const auto version = read_at<uint32_t>(bytes, sizeof(kMagic));
  if (version != kModelFileVersion)
    throw ModelFileError(path.string() + ": model file format version " + std::to_string(version) +
                         ", but this build reads version " + std::to_string(kModelFileVersion) +
                         "; retrain the model or use a matching cubsim build");
  const auto size = read_at<uint64_t>(bytes, sizeof(kMagic) + sizeof(uint32_t));
  const auto checksum =
      read_at<uint64_t>(bytes, sizeof(kMagic) + sizeof(uint32_t) + sizeof(uint64_t));
  if (bytes.size() - kHeaderSize != size)
    throw ModelFileError(path.string() + ": model file is truncated or padded (" +
                         std::to_string(bytes.size() - kHeaderSize) +
                         " payload bytes, header says " + std::to_string(size) +
                         "); retrain or restore the file");
  std::vector<uint8_t> payload(bytes.begin() + kHeaderSize, bytes.end());
  if (fnv1a64(payload) != checksum)
    throw ModelFileError(path.string() +
                         ": model file is corrupted (checksum mismatch); retrain "
                         "or restore the file");
  return payload;
}

}  // namespace cubsim::nn
