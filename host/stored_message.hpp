// One message as the port bus keeps it: owned copies of every array and string, and the C
// struct pointing into them. assign() reuses the buffers of the previous message on the port,
// so that a steady stream of same-shaped messages allocates nothing.
#pragma once

#include <cubsim/cubsim.h>

#include <cstdint>
#include <vector>

namespace cubsim::host {

class StoredMessage {
 public:
  // Copies `payload`, a struct of message type `type`; throws std::invalid_argument when it is
  // malformed (null, a size below the ABI's, an image stride below its row).
  void assign(int32_t type, const void* payload);
  const void* payload() const { return payload_; }

 private:
  // Strings go into one buffer; their pointers are fixed up once it stops growing.
  class StringTable {
   public:
    void clear();
    size_t add(const char* text);  // returns a slot; nullptr is kept as nullptr
    const char* const* finish(size_t first_slot, size_t count);
    const char* at(size_t slot) const;
    void fix_up();

   private:
    std::vector<char> text_;
    std::vector<int64_t> offsets_;  // -1: a null string
    std::vector<const char*> pointers_;
  };

  template <typename T>
  const T* copy_into(std::vector<uint8_t>& buffer, const T* data, size_t count);
  const char* const* copy_names(const char* const* names, uint32_t count);

  void copy_vector(const cubsim_vector& m);
  void copy_image(const cubsim_image& m);
  void copy_audio(const cubsim_audio& m);
  void copy_text(const cubsim_text& m);
  void copy_joint_state(const cubsim_joint_state& m);
  void copy_joint_command(const cubsim_joint_command& m);
  void copy_contacts(const cubsim_contacts& m);
  void copy_poses(const cubsim_poses& m);

  StringTable strings_;
  std::vector<uint8_t> arrays_[4];  // at most four arrays per message type
  std::vector<cubsim_contact> contact_items_;
  union {
    cubsim_vector vector;
    cubsim_image image;
    cubsim_audio audio;
    cubsim_text text;
    cubsim_joint_state joint_state;
    cubsim_joint_command joint_command;
    cubsim_contacts contacts;
    cubsim_poses poses;
  } c_{};
  const void* payload_ = nullptr;
};

}  // namespace cubsim::host
