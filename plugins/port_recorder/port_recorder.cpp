// Records ports to CSV files, one per port, for plotting and for comparing runs byte for byte.
#include <cubsim/plugin.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace {

// FNV-1a over everything written, so a report can say whether two runs wrote the same bytes.
struct Digest {
  uint64_t value = 0xcbf29ce484222325ULL;
  void add(const std::string& text) {
    for (unsigned char c : text) value = (value ^ c) * 0x100000001b3ULL;
  }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(value));
    return out;
  }
};

std::string file_name_for(const std::string& port) {
  std::string name;
  for (char c : port.substr(1)) name += (c == '/') ? '_' : c;
  return name + ".csv";
}

std::string number(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.17g", v);
  return out;
}

// The columns of one message: a header (written once) and a row.
struct Columns {
  std::vector<std::string> header;
  std::vector<double> values;
};

Columns columns_of(const cubsim_message& m) {
  Columns c;
  auto add = [&](const std::string& name, double v) {
    c.header.push_back(name);
    c.values.push_back(v);
  };
  switch (m.type) {
    case CUBSIM_MSG_VECTOR: {
      const auto v = cubsim::Vector::from(*static_cast<const cubsim_vector*>(m.payload));
      for (size_t i = 0; i < v.values.size(); ++i)
        add(v.names.empty() ? "v" + std::to_string(i) : v.names[i], v.values[i]);
      break;
    }
    case CUBSIM_MSG_JOINT_STATE: {
      const auto s = cubsim::JointState::from(*static_cast<const cubsim_joint_state*>(m.payload));
      for (size_t i = 0; i < s.names.size(); ++i) {
        if (!s.position.empty()) add(s.names[i] + ".position", s.position[i]);
        if (!s.velocity.empty()) add(s.names[i] + ".velocity", s.velocity[i]);
        if (!s.effort.empty()) add(s.names[i] + ".effort", s.effort[i]);
      }
      break;
    }
    case CUBSIM_MSG_POSES: {
      const auto p = cubsim::Poses::from(*static_cast<const cubsim_poses*>(m.payload));
      static const char* axes[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
      for (size_t i = 0; i < p.names.size(); ++i)
        for (int k = 0; k < CUBSIM_POSE_SIZE; ++k)
          add(p.names[i] + "." + axes[k], p.poses[i * CUBSIM_POSE_SIZE + static_cast<size_t>(k)]);
      break;
    }
    default:
      throw std::runtime_error("port_recorder records vector, joint_state and poses ports only");
  }
  return c;
}

struct Recording {
  std::string port;
  int32_t id = -1;
  std::unique_ptr<std::ofstream> file;
  uint64_t last_sequence = 0;
  bool header_written = false;
};

}  // namespace

class PortRecorder : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    ports_ = required_param<std::vector<std::string>>("ports");
    const auto types = param<std::vector<std::string>>("types", {});
    if (types.size() != ports_.size())
      throw std::runtime_error("give one type per port in 'types' (vector, joint_state or poses)");
    for (size_t i = 0; i < ports_.size(); ++i) {
      Recording r;
      r.port = ports_[i];
      const cubsim_host_services* s = host().services();
      r.id = s->open_port(s->host, r.port.c_str(), type_code(types[i]), CUBSIM_PORT_IN);
      if (r.id < 0) throw std::runtime_error("cannot open port " + r.port);
      recordings_.push_back(std::move(r));
    }
  }

  void step(double /*sim_time*/, double /*dt*/) override {
    for (auto& r : recordings_) record(r);
  }

  void stop() override {
    for (auto& r : recordings_)
      if (r.file) r.file->flush();
    host().report("rows", static_cast<double>(rows_));
    host().report_json("digest", "\"" + digest_.hex() + "\"");
  }

 private:
  static int32_t type_code(const std::string& type) {
    if (type == "vector") return CUBSIM_MSG_VECTOR;
    if (type == "joint_state") return CUBSIM_MSG_JOINT_STATE;
    if (type == "poses") return CUBSIM_MSG_POSES;
    throw std::runtime_error("unknown port type '" + type + "': use vector, joint_state or poses");
  }

  void record(Recording& r) {
    const cubsim_host_services* s = host().services();
    const cubsim_message* m = nullptr;
    if (s->read(s->host, r.id, &m) != 1 || m->sequence == r.last_sequence) return;
    r.last_sequence = m->sequence;
    const Columns c = columns_of(*m);
    if (!r.file) {
      r.file = std::make_unique<std::ofstream>(host().output_dir() + "/" + file_name_for(r.port));
      if (!*r.file) throw std::runtime_error("cannot write the recording of " + r.port);
    }
    std::ostringstream line;
    if (!r.header_written) {
      line << "time";
      for (const auto& h : c.header) line << ',' << h;
      line << '\n';
      r.header_written = true;
    }
    line << number(m->stamp);
    for (double v : c.values) line << ',' << number(v);
    line << '\n';
    digest_.add(line.str());
    *r.file << line.str();
    ++rows_;
  }

  std::vector<std::string> ports_;
  std::vector<Recording> recordings_;
  Digest digest_;
  uint64_t rows_ = 0;
};

CUBSIM_PLUGIN(PortRecorder, "port_recorder", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Records vector, joint-state and pose ports to CSV with a digest of the bytes")
