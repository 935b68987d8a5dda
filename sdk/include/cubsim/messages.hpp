// Owning C++ message types. Each knows its ABI type code and how to expose itself as the
// C struct the host copies on publish (`view()`), and how to be read back from that struct
// (`from()`).
#ifndef CUBSIM_MESSAGES_HPP
#define CUBSIM_MESSAGES_HPP

#include <cubsim/cubsim.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cubsim {

namespace detail {
inline std::vector<const char*> c_strings(const std::vector<std::string>& names) {
  std::vector<const char*> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(n.c_str());
  return out;
}
inline std::vector<std::string> strings(const char* const* names, uint32_t count) {
  std::vector<std::string> out;
  if (names == nullptr) return out;
  for (uint32_t i = 0; i < count; ++i) out.emplace_back(names[i] ? names[i] : "");
  return out;
}
template <typename T>
std::vector<T> copy(const T* data, uint32_t count) {
  return data ? std::vector<T>(data, data + count) : std::vector<T>();
}
}  // namespace detail

struct Vector {
  static constexpr int32_t kType = CUBSIM_MSG_VECTOR;
  using CType = cubsim_vector;
  std::vector<double> values;
  std::vector<std::string> names;  // empty, or one per value

  struct View {
    cubsim_vector c{};
    std::vector<const char*> names;
  };
  View view() const {
    View v;
    v.names = detail::c_strings(names);
    v.c = {sizeof(cubsim_vector), static_cast<uint32_t>(values.size()), values.data(),
           names.empty() ? nullptr : v.names.data()};
    return v;
  }
  static Vector from(const cubsim_vector& c) {
    return {detail::copy(c.values, c.count), detail::strings(c.names, c.count)};
  }
};

struct Image {
  static constexpr int32_t kType = CUBSIM_MSG_IMAGE;
  using CType = cubsim_image;
  uint32_t width = 0, height = 0, channels = 3;
  std::vector<uint8_t> pixels;  // tightly packed rows
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, CUBSIM_POSE_SIZE> pose{0, 0, 0, 1, 0, 0, 0};

  struct View {
    cubsim_image c{};
  };
  View view() const {
    View v;
    v.c = {sizeof(cubsim_image), width, height, channels, width * channels, pixels.data(),
           fx, fy, cx, cy, {}};
    for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) v.c.pose[i] = pose[i];
    return v;
  }
  static Image from(const cubsim_image& c) {
    Image m;
    m.width = c.width;
    m.height = c.height;
    m.channels = c.channels;
    m.pixels.resize(static_cast<size_t>(c.width) * c.height * c.channels);
    for (uint32_t row = 0; row < c.height; ++row)
      std::copy(c.pixels + static_cast<size_t>(row) * c.stride,
                c.pixels + static_cast<size_t>(row) * c.stride + c.width * c.channels,
                m.pixels.begin() + static_cast<ptrdiff_t>(row) * c.width * c.channels);
    m.fx = c.fx, m.fy = c.fy, m.cx = c.cx, m.cy = c.cy;
    for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) m.pose[i] = c.pose[i];
    return m;
  }
};

struct Audio {
  static constexpr int32_t kType = CUBSIM_MSG_AUDIO;
  using CType = cubsim_audio;
  uint32_t sample_rate = 8000;
  std::vector<float> samples;

  struct View {
    cubsim_audio c{};
  };
  View view() const {
    return {{sizeof(cubsim_audio), sample_rate, static_cast<uint32_t>(samples.size()),
             samples.data()}};
  }
  static Audio from(const cubsim_audio& c) { return {c.sample_rate, detail::copy(c.samples, c.count)}; }
};

struct Text {
  static constexpr int32_t kType = CUBSIM_MSG_TEXT;
  using CType = cubsim_text;
  std::string text;

  struct View {
    cubsim_text c{};
  };
  View view() const {
    return {{sizeof(cubsim_text), static_cast<uint32_t>(text.size()), text.data()}};
  }
  static Text from(const cubsim_text& c) { return {std::string(c.text, c.length)}; }
};

struct JointState {
  static constexpr int32_t kType = CUBSIM_MSG_JOINT_STATE;
  using CType = cubsim_joint_state;
  std::vector<std::string> names;
  std::vector<double> position, velocity, effort;

  struct View {
    cubsim_joint_state c{};
    std::vector<const char*> names;
  };
  View view() const {
    View v;
    v.names = detail::c_strings(names);
    auto or_null = [](const std::vector<double>& x) { return x.empty() ? nullptr : x.data(); };
    v.c = {sizeof(cubsim_joint_state), static_cast<uint32_t>(names.size()),
           names.empty() ? nullptr : v.names.data(), or_null(position), or_null(velocity),
           or_null(effort)};
    return v;
  }
  static JointState from(const cubsim_joint_state& c) {
    return {detail::strings(c.names, c.count), detail::copy(c.position, c.count),
            detail::copy(c.velocity, c.count), detail::copy(c.effort, c.count)};
  }
};

struct JointCommand {
  static constexpr int32_t kType = CUBSIM_MSG_JOINT_COMMAND;
  using CType = cubsim_joint_command;
  std::vector<std::string> names;  // empty: the port's joints in order
  std::vector<int32_t> modes;
  std::vector<double> values;
  std::vector<double> ref_speed;  // empty: no limit

  struct View {
    cubsim_joint_command c{};
    std::vector<const char*> names;
  };
  View view() const {
    View v;
    v.names = detail::c_strings(names);
    v.c = {sizeof(cubsim_joint_command), static_cast<uint32_t>(values.size()),
           names.empty() ? nullptr : v.names.data(), modes.data(), values.data(),
           ref_speed.empty() ? nullptr : ref_speed.data()};
    return v;
  }
  static JointCommand from(const cubsim_joint_command& c) {
    return {detail::strings(c.names, c.count), detail::copy(c.modes, c.count),
            detail::copy(c.values, c.count), detail::copy(c.ref_speed, c.count)};
  }
};

struct Contact {
  std::string body_a, body_b;
  std::array<double, 3> position{}, normal{};
  double depth = 0, normal_force = 0;
};

struct Contacts {
  static constexpr int32_t kType = CUBSIM_MSG_CONTACTS;
  using CType = cubsim_contacts;
  std::vector<Contact> contacts;

  struct View {
    cubsim_contacts c{};
    std::vector<cubsim_contact> items;
  };
  View view() const {
    View v;
    for (const auto& k : contacts) {
      cubsim_contact c{sizeof(cubsim_contact),
                       k.body_a.empty() ? nullptr : k.body_a.c_str(),
                       k.body_b.empty() ? nullptr : k.body_b.c_str(),
                       {k.position[0], k.position[1], k.position[2]},
                       {k.normal[0], k.normal[1], k.normal[2]},
                       k.depth,
                       k.normal_force};
      v.items.push_back(c);
    }
    v.c = {sizeof(cubsim_contacts), static_cast<uint32_t>(v.items.size()), v.items.data()};
    return v;
  }
  static Contacts from(const cubsim_contacts& c) {
    Contacts m;
    for (uint32_t i = 0; i < c.count; ++i) {
      const cubsim_contact& k = c.contacts[i];
      Contact x;
      x.body_a = k.body_a ? k.body_a : "";
      x.body_b = k.body_b ? k.body_b : "";
      for (int j = 0; j < 3; ++j) x.position[j] = k.position[j], x.normal[j] = k.normal[j];
      x.depth = k.depth;
      x.normal_force = k.normal_force;
      m.contacts.push_back(x);
    }
    return m;
  }
};

struct Poses {
  static constexpr int32_t kType = CUBSIM_MSG_POSES;
  using CType = cubsim_poses;
  std::vector<std::string> names;
  std::vector<double> poses;  // 7 per name

  struct View {
    cubsim_poses c{};
    std::vector<const char*> names;
  };
  View view() const {
    View v;
    v.names = detail::c_strings(names);
    v.c = {sizeof(cubsim_poses), static_cast<uint32_t>(names.size()), v.names.data(),
           poses.data()};
    return v;
  }
  static Poses from(const cubsim_poses& c) {
    return {detail::strings(c.names, c.count),
            detail::copy(c.poses, c.count * CUBSIM_POSE_SIZE)};
  }
};

}  // namespace cubsim

#endif  // CUBSIM_MESSAGES_HPP
