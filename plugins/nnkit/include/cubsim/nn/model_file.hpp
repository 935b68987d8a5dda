// Model files: every kit model saves to and loads from one versioned file format.
//
// Layout (the machine's byte order):
//   8 bytes  "CSNNMODL"
//   u32      file format version (kModelFileVersion)
//   u64      payload size in bytes
//   u64      FNV-1a 64-bit checksum of the payload
//   payload  a cubsim state blob (cubsim/state.hpp): magic "CUBS", the model kind
//            ("nn.mlp", "nn.som", ...), the kind's own version, then the model's fields.
//
// Files are written atomically: a temporary file in the same folder, flushed to disk with
// fsync, then renamed over the target, so a crash leaves either the old file or the new one.
// Reading refuses, with a ModelFileError naming the file, a file of another format version,
// a truncated or corrupted file (checksum), and a file holding another kind of model.
#ifndef CUBSIM_NN_MODEL_FILE_HPP
#define CUBSIM_NN_MODEL_FILE_HPP

#include <cstdint>
#include <cubsim/state.hpp>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace cubsim::nn {

constexpr uint32_t kModelFileVersion = 1;

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

uint64_t fnv1a64(const std::vector<uint8_t>& bytes);
void write_model_file(const std::filesystem::path& path, const std::vector<uint8_t>& payload);
std::vector<uint8_t> read_model_file(const std::filesystem::path& path);

template <typename Model>
void save_model(const std::filesystem::path& path, const Model& model) {
  StateWriter out(Model::kKind, Model::kVersion);
  model.save(out);
  write_model_file(path, out.bytes());
}

template <typename Model>
Model load_model(const std::filesystem::path& path) {
  const std::vector<uint8_t> payload = read_model_file(path);
  try {
    StateReader in(payload, Model::kKind, Model::kVersion, Model::kVersion);
    Model model = Model::load(in);
    if (!in.at_end()) throw std::runtime_error("unexpected bytes after the model");
    return model;
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::exception& e) {
    throw ModelFileError(path.string() + ": cannot load a " + Model::kKind + " model: " + e.what() +
                         "; retrain the model or point to the right file");
  }
}

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_MODEL_FILE_HPP
