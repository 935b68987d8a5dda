// Versioned binary state blobs for save_state / load_state (hot swap) and for model files.
//
// A blob starts with a header: magic "CUBS", the plugin's name and its state version. A reader
// checks both and refuses a blob of another plugin, or of a version it cannot read, by name.
#ifndef CUBSIM_STATE_HPP
#define CUBSIM_STATE_HPP

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace cubsim {

class StateWriter {
 public:
  StateWriter(const std::string& plugin, uint32_t version) {
    raw("CUBS", 4);
    put(plugin);
    put(version);
  }
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "put() takes plain values");
    raw(&value, sizeof(T));
  }
  void put(const std::string& text) {
    put(static_cast<uint64_t>(text.size()));
    raw(text.data(), text.size());
  }
  template <typename T>
  void put(const std::vector<T>& items) {
    put(static_cast<uint64_t>(items.size()));
    if constexpr (std::is_trivially_copyable_v<T>) {
      raw(items.data(), items.size() * sizeof(T));
    } else {
      for (const auto& item : items) put(item);
    }
  }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  void raw(const void* data, size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  std::vector<uint8_t> bytes_;
};

class StateReader {
 public:
  // Throws unless the blob is `plugin`'s and its version is within [oldest, newest].
  StateReader(const std::vector<uint8_t>& bytes, const std::string& plugin, uint32_t oldest,
              uint32_t newest)
      : bytes_(bytes) {
    char magic[4];
    raw(magic, 4);
    if (std::memcmp(magic, "CUBS", 4) != 0) throw std::runtime_error("not a cubsim state blob");
    const std::string owner = get<std::string>();
    if (owner != plugin)
      throw std::runtime_error("state belongs to plugin '" + owner + "', not '" + plugin + "'");
    version_ = get<uint32_t>();
    if (version_ < oldest || version_ > newest)
      throw std::runtime_error("plugin '" + plugin + "' reads state versions " +
                               std::to_string(oldest) + " to " + std::to_string(newest) +
                               ", not version " + std::to_string(version_));
  }
  uint32_t version() const { return version_; }

  template <typename T>
  T get() {
    if constexpr (std::is_same_v<T, std::string>) {
      const auto n = get<uint64_t>();
      check(n);
      std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
      at_ += n;
      return s;
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "get() reads plain values");
      T value;
      raw(&value, sizeof(T));
      return value;
    }
  }
  template <typename T>
  std::vector<T> get_vector() {
    const auto n = get<uint64_t>();
    std::vector<T> items;
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("state blob is truncated");
      items.resize(n);
      raw(items.data(), n * sizeof(T));
    } else {
      for (uint64_t i = 0; i < n; ++i) items.push_back(get<T>());
    }
    return items;
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  void check(uint64_t size) const {
    if (size > bytes_.size() - at_) throw std::runtime_error("state blob is truncated");
  }
  void raw(void* out, size_t size) {
    check(size);
    if (size == 0) return;  // an empty vector's data() may be null, which memcpy must not get
    std::memcpy(out, bytes_.data() + at_, size);
    at_ += size;
  }
  const std::vector<uint8_t>& bytes_;
  size_t at_ = 0;
  uint32_t version_ = 0;
};

}  // namespace cubsim

#endif  // CUBSIM_STATE_HPP
