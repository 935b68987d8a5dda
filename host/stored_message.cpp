#include "stored_message.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace cubsim::host {

namespace {
void require_size(uint32_t got, size_t needed, const char* what) {
  if (got < needed)
    throw std::invalid_argument(std::string("a ") + what + " message has size " +
                                std::to_string(got) + ", smaller than the ABI's " +
                                std::to_string(needed));
}
}  // namespace

void StoredMessage::StringTable::clear() {
  text_.clear();
  offsets_.clear();
}

size_t StoredMessage::StringTable::add(const char* text) {
  if (text == nullptr) {
    offsets_.push_back(-1);
  } else {
    offsets_.push_back(static_cast<int64_t>(text_.size()));
    text_.insert(text_.end(), text, text + std::strlen(text) + 1);
  }
  return offsets_.size() - 1;
}

void StoredMessage::StringTable::fix_up() {
  pointers_.resize(offsets_.size());
  for (size_t i = 0; i < offsets_.size(); ++i)
    pointers_[i] = offsets_[i] < 0 ? nullptr : text_.data() + offsets_[i];
}

const char* const* StoredMessage::StringTable::finish(size_t first_slot, size_t) {
  return pointers_.data() + first_slot;
}

const char* StoredMessage::StringTable::at(size_t slot) const { return pointers_[slot]; }

template <typename T>
const T* StoredMessage::copy_into(std::vector<uint8_t>& buffer, const T* data, size_t count) {
  if (data == nullptr || count == 0) return nullptr;
  buffer.resize(count * sizeof(T));
  std::memcpy(buffer.data(), data, count * sizeof(T));
  return reinterpret_cast<const T*>(buffer.data());
}

const char* const* StoredMessage::copy_names(const char* const* names, uint32_t count) {
  strings_.clear();
  if (names == nullptr) return nullptr;
  for (uint32_t i = 0; i < count; ++i) strings_.add(names[i] ? names[i] : "");
  strings_.fix_up();
  return strings_.finish(0, count);
}

void StoredMessage::assign(int32_t type, const void* payload) {
  if (payload == nullptr) throw std::invalid_argument("publish with a null payload");
  switch (type) {
    case CUBSIM_MSG_VECTOR: copy_vector(*static_cast<const cubsim_vector*>(payload)); break;
    case CUBSIM_MSG_IMAGE: copy_image(*static_cast<const cubsim_image*>(payload)); break;
    case CUBSIM_MSG_AUDIO: copy_audio(*static_cast<const cubsim_audio*>(payload)); break;
    case CUBSIM_MSG_TEXT: copy_text(*static_cast<const cubsim_text*>(payload)); break;
    case CUBSIM_MSG_JOINT_STATE:
      copy_joint_state(*static_cast<const cubsim_joint_state*>(payload));
      break;
    case CUBSIM_MSG_JOINT_COMMAND:
      copy_joint_command(*static_cast<const cubsim_joint_command*>(payload));
      break;
    case CUBSIM_MSG_CONTACTS: copy_contacts(*static_cast<const cubsim_contacts*>(payload)); break;
    case CUBSIM_MSG_POSES: copy_poses(*static_cast<const cubsim_poses*>(payload)); break;
    default: throw std::invalid_argument("unknown message type " + std::to_string(type));
  }
}

void StoredMessage::copy_vector(const cubsim_vector& m) {
  require_size(m.size, sizeof(cubsim_vector), "vector");
  c_.vector = m;
  c_.vector.size = sizeof(cubsim_vector);
  c_.vector.values = copy_into(arrays_[0], m.values, m.count);
  c_.vector.names = copy_names(m.names, m.count);
  payload_ = &c_.vector;
}

void StoredMessage::copy_image(const cubsim_image& m) {
  require_size(m.size, sizeof(cubsim_image), "image");
  if (m.stride < m.width * m.channels)
    throw std::invalid_argument("an image's stride is smaller than width * channels");
  c_.image = m;
  c_.image.size = sizeof(cubsim_image);
  c_.image.pixels = copy_into(arrays_[0], m.pixels, static_cast<size_t>(m.stride) * m.height);
  payload_ = &c_.image;
}

void StoredMessage::copy_audio(const cubsim_audio& m) {
  require_size(m.size, sizeof(cubsim_audio), "audio");
  c_.audio = m;
  c_.audio.size = sizeof(cubsim_audio);
  c_.audio.samples = copy_into(arrays_[0], m.samples, m.count);
  payload_ = &c_.audio;
}

void StoredMessage::copy_text(const cubsim_text& m) {
  require_size(m.size, sizeof(cubsim_text), "text");
  c_.text = m;
  c_.text.size = sizeof(cubsim_text);
  c_.text.text = copy_into(arrays_[0], m.text, m.length);
  if (c_.text.text == nullptr) c_.text.text = "";
  payload_ = &c_.text;
}

void StoredMessage::copy_joint_state(const cubsim_joint_state& m) {
  require_size(m.size, sizeof(cubsim_joint_state), "joint state");
  c_.joint_state = m;
  c_.joint_state.size = sizeof(cubsim_joint_state);
  c_.joint_state.names = copy_names(m.names, m.count);
  c_.joint_state.position = copy_into(arrays_[0], m.position, m.count);
  c_.joint_state.velocity = copy_into(arrays_[1], m.velocity, m.count);
  c_.joint_state.effort = copy_into(arrays_[2], m.effort, m.count);
  payload_ = &c_.joint_state;
}

void StoredMessage::copy_joint_command(const cubsim_joint_command& m) {
  require_size(m.size, sizeof(cubsim_joint_command), "joint command");
  c_.joint_command = m;
  c_.joint_command.size = sizeof(cubsim_joint_command);
  c_.joint_command.names = copy_names(m.names, m.count);
  c_.joint_command.modes = copy_into(arrays_[0], m.modes, m.count);
  c_.joint_command.values = copy_into(arrays_[1], m.values, m.count);
  c_.joint_command.ref_speed = copy_into(arrays_[2], m.ref_speed, m.count);
  payload_ = &c_.joint_command;
}

void StoredMessage::copy_contacts(const cubsim_contacts& m) {
  require_size(m.size, sizeof(cubsim_contacts), "contacts");
  const uint32_t count = m.contacts ? m.count : 0;
  contact_items_.assign(m.contacts, m.contacts + count);
  strings_.clear();
  for (const cubsim_contact& item : contact_items_) {
    require_size(item.size, sizeof(cubsim_contact), "contact");
    strings_.add(item.body_a);
    strings_.add(item.body_b);
  }
  strings_.fix_up();
  for (size_t i = 0; i < contact_items_.size(); ++i) {
    contact_items_[i].size = sizeof(cubsim_contact);
    contact_items_[i].body_a = strings_.at(2 * i);
    contact_items_[i].body_b = strings_.at(2 * i + 1);
  }
  c_.contacts = {sizeof(cubsim_contacts), count, contact_items_.data()};
  payload_ = &c_.contacts;
}

void StoredMessage::copy_poses(const cubsim_poses& m) {
  require_size(m.size, sizeof(cubsim_poses), "poses");
  c_.poses = m;
  c_.poses.size = sizeof(cubsim_poses);
  c_.poses.names = copy_names(m.names, m.count);
  c_.poses.poses = copy_into(arrays_[0], m.poses, static_cast<size_t>(m.count) * CUBSIM_POSE_SIZE);
  payload_ = &c_.poses;
}

}  // namespace cubsim::host
