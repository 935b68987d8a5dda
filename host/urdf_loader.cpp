// URDF (links, joints, materials) into a RobotModel; extension elements are skipped.
#include <cubsim/cubsim.h>
#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "part_map_loader.hpp"
#include "robot_model.hpp"
#include "xml_reading.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

using Rgba = std::array<float, 4>;

std::vector<fs::path> ros_package_path() {
  std::vector<fs::path> folders;
  const char* variable = std::getenv("ROS_PACKAGE_PATH");
  if (variable == nullptr) return folders;
  std::stringstream list(variable);
  std::string folder;
  while (std::getline(list, folder, ':')) {
    if (!folder.empty()) folders.emplace_back(folder);
  }
  return folders;
}

// The file `rest` inside a folder named `package` at or above `start`, or one of its children.
std::optional<fs::path> find_in_package(const std::string& package, const fs::path& rest,
                                        const fs::path& start) {
  std::error_code error;
  for (fs::path folder = fs::absolute(start, error); !folder.empty();
       folder = folder.parent_path()) {
    if (folder.filename() == package && fs::exists(folder / rest, error)) return folder / rest;
    if (fs::exists(folder / package / rest, error)) return folder / package / rest;
    if (folder == folder.parent_path()) break;
  }
  return std::nullopt;
}

std::optional<fs::path> resolve_package_uri(const std::string& uri, const fs::path& urdf_folder) {
  const std::string body = uri.substr(std::string("package://").size());
  const size_t slash = body.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::string package = body.substr(0, slash);
  const fs::path rest = body.substr(slash + 1);
  if (auto found = find_in_package(package, rest, urdf_folder)) return found;
  std::error_code error;
  for (const fs::path& root : ros_package_path()) {
    if (root.filename() == package && fs::exists(root / rest, error)) return root / rest;
    if (fs::exists(root / package / rest, error)) return root / package / rest;
  }
  return std::nullopt;
}

class UrdfReader {
 public:
  explicit UrdfReader(const fs::path& file) : xml_(file, "URDF") {}

  RobotModel read() {
    const XMLElement& robot_element = xml_.root_named("robot");
    model_.file = xml_.path();
    model_.name = xml_.required_text(robot_element, "name", "give the robot a name");
    read_materials(robot_element);
    for (const XMLElement* e = robot_element.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") add_link(*e);
      if (tag == "joint") add_joint(*e);
      // Everything else (<gazebo>, <transmission>, <sensor>, ...) belongs to other tools.
    }
    if (model_.links.empty()) {
      xml_.fail(robot_element,
                "robot '" + model_.name + "' has no <link>; a URDF needs at least one");
    }
    check_tree(robot_element);
    return std::move(model_);
  }

 private:
  void read_materials(const XMLElement& robot_element) {
    for (const XMLElement* e = robot_element.FirstChildElement("material"); e;
         e = e->NextSiblingElement("material")) {
      const std::string name = xml_.required_text(*e, "name", "top-level materials are named");
      if (std::optional<Rgba> rgba = inline_colour(*e)) materials_[name] = *rgba;
    }
  }

  std::optional<Rgba> inline_colour(const XMLElement& material) {
    const XMLElement* colour = material.FirstChildElement("color");
    if (colour == nullptr) return std::nullopt;
    std::optional<std::vector<double>> values = xml_.numbers(*colour, "rgba", 4);
    if (!values) xml_.fail(*colour, "<color> needs rgba=\"r g b a\" (each 0..1)");
    Rgba rgba{};
    for (size_t i = 0; i < 4; ++i) {
      if ((*values)[i] < 0 || (*values)[i] > 1) {
        xml_.fail(*colour, "rgba components must lie in 0..1");
      }
      rgba[i] = static_cast<float>((*values)[i]);
    }
    return rgba;
  }

  Transform read_origin(const XMLElement& owner) {
    Transform origin;
    const XMLElement* e = owner.FirstChildElement("origin");
    if (e == nullptr) return origin;
    origin.position = xml_.vector3_or(*e, "xyz", Eigen::Vector3d::Zero());
    origin.rotation = rotation_from_rpy(xml_.vector3_or(*e, "rpy", Eigen::Vector3d::Zero()));
    return origin;
  }

  // The element's name attribute, refused when missing or already taken by another `what`.
  std::string unique_name(const XMLElement& e, const std::string& what,
                          std::set<std::string>& taken) {
    const std::string name =
        xml_.required_text(e, "name", "every <" + what + "> needs a unique name");
    if (!taken.insert(name).second)
      xml_.fail(e, "duplicate " + what + " '" + name + "'; " + what + " names must be unique");
    return name;
  }

  void add_link(const XMLElement& e) {
    Link link;
    link.where = xml_.where(e);
    link.name = unique_name(e, "link", link_names_);
    if (const XMLElement* inertial = e.FirstChildElement("inertial")) {
      link.inertial = read_inertial(*inertial, link.name);
    }
    for (const XMLElement* v = e.FirstChildElement("visual"); v;
         v = v->NextSiblingElement("visual")) {
      link.visuals.push_back({read_origin(*v), read_geometry(*v), read_visual_colour(*v)});
    }
    for (const XMLElement* c = e.FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      link.collisions.push_back({read_origin(*c), read_geometry(*c)});
    }
    model_.links.push_back(std::move(link));
  }

  Inertial read_inertial(const XMLElement& e, const std::string& link) {
    Inertial inertial;
    inertial.origin = read_origin(e);
    const XMLElement* mass = e.FirstChildElement("mass");
    if (mass == nullptr)
      xml_.fail(e, "<inertial> of link '" + link + "' needs <mass value=\"kg\"/>");
    inertial.mass = xml_.required_number(*mass, "value");
    if (inertial.mass < 0) {
      xml_.fail(*mass, "link '" + link + "' has a negative mass; masses are >= 0 kg");
    }
    const XMLElement* inertia = e.FirstChildElement("inertia");
    if (inertia == nullptr) {
      xml_.fail(e,
                "<inertial> of link '" + link + "' needs <inertia ixx= ixy= ixz= iyy= iyz= izz=/>");
    }
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    for (size_t i = 0; i < 6; ++i) inertial.inertia[i] = xml_.required_number(*inertia, names[i]);
    if (inertial.mass > 0) check_inertia(*inertia, inertial.inertia, link);
    return inertial;
  }

  void check_inertia(const XMLElement& e, const std::array<double, 6>& i, const std::string& link) {
    if (i[0] < 0 || i[3] < 0 || i[5] < 0) {
      xml_.fail(e,
                "link '" + link + "' has a negative moment of inertia (ixx, iyy, izz must be > 0)");
    }
    Eigen::Matrix3d tensor;
    tensor << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(tensor).eigenvalues()[0];
    if (smallest <= 0) {
      xml_.fail(e, "inertia of link '" + link +
                       "' is not positive definite (smallest principal moment " +
                       std::to_string(smallest) + "); give a body with mass a real inertia tensor");
    }
  }

  Geometry read_geometry(const XMLElement& owner) {
    const XMLElement* geometry = owner.FirstChildElement("geometry");
    if (geometry == nullptr || geometry->FirstChildElement() == nullptr) {
      xml_.fail(owner, "<" + std::string(owner.Name()) +
                           "> needs <geometry> with a <box>, <cylinder>, <sphere> or <mesh>");
    }
    const XMLElement& shape = *geometry->FirstChildElement();
    const std::string tag = shape.Name();
    Geometry result;
    if (tag == "box") {
      result.shape = CUBSIM_SHAPE_BOX;
      std::optional<std::vector<double>> size = xml_.numbers(shape, "size", 3);
      if (!size) xml_.fail(shape, "<box> needs size=\"x y z\" in metres");
      std::copy(size->begin(), size->end(), result.dims.begin());
    } else if (tag == "sphere") {
      result.shape = CUBSIM_SHAPE_SPHERE;
      result.dims[0] = xml_.required_number(shape, "radius");
    } else if (tag == "cylinder") {
      result.shape = CUBSIM_SHAPE_CYLINDER;
      result.dims[0] = xml_.required_number(shape, "radius");
      result.dims[1] = xml_.required_number(shape, "length");
    } else if (tag == "mesh") {
      result.shape = CUBSIM_SHAPE_MESH;
      Eigen::Vector3d scale = xml_.vector3_or(shape, "scale", Eigen::Vector3d::Ones());
      result.dims = {scale.x(), scale.y(), scale.z()};
      result.mesh_uri =
          resolve_mesh(xml_.required_text(shape, "filename", "name the mesh file"), shape);
      return result;
    } else {
      xml_.fail(shape, "unknown geometry <" + tag + ">; use box, cylinder, sphere or mesh");
    }
    const size_t used = tag == "box" ? 3 : tag == "cylinder" ? 2 : 1;
    for (size_t i = 0; i < used; ++i) {
      if (result.dims[i] <= 0) xml_.fail(shape, "<" + tag + "> sizes must be positive (metres)");
    }
    return result;
  }

  std::string resolve_mesh(const std::string& uri, const XMLElement& e) {
    const fs::path folder = xml_.path().parent_path();
    std::optional<fs::path> resolved;
    std::error_code error;
    if (uri.rfind("package://", 0) == 0) {
      resolved = resolve_package_uri(uri, folder);
    } else {
      fs::path path = uri.rfind("file://", 0) == 0 ? fs::path(uri.substr(7)) : fs::path(uri);
      if (path.is_relative()) path = folder / path;
      if (fs::exists(path, error)) resolved = path;
    }
    if (resolved) return resolved->lexically_normal().string();
    const std::string warning = xml_.where(e).str() + ": mesh '" + uri +
                                "' not found (kept as written; it is only needed for drawing)";
    spdlog::warn("{}", warning);
    model_.warnings.push_back(warning);
    return uri;
  }

  Rgba read_visual_colour(const XMLElement& visual) {
    Rgba rgba{0.7f, 0.7f, 0.7f, 1.0f};
    const XMLElement* material = visual.FirstChildElement("material");
    if (material == nullptr) return rgba;
    if (std::optional<Rgba> inline_rgba = inline_colour(*material)) return *inline_rgba;
    // A name only: a top-level material, or one another tool (Gazebo) defines; keep the default.
    if (std::optional<std::string> name = xml_.text(*material, "name")) {
      auto found = materials_.find(*name);
      if (found != materials_.end()) return found->second;
    }
    return rgba;
  }

  static std::optional<int> joint_type(const std::string& name) {
    static const std::map<std::string, int> types = {{"revolute", CUBSIM_JOINT_REVOLUTE},
                                                     {"continuous", CUBSIM_JOINT_CONTINUOUS},
                                                     {"prismatic", CUBSIM_JOINT_PRISMATIC},
                                                     {"fixed", CUBSIM_JOINT_FIXED}};
    auto found = types.find(name);
    if (found == types.end()) return std::nullopt;
    return found->second;
  }

  void add_joint(const XMLElement& e) {
    Joint joint;
    joint.where = xml_.where(e);
    joint.name = unique_name(e, "joint", joint_names_);
    const std::string type =
        xml_.required_text(e, "type", "use revolute, continuous, prismatic or fixed");
    if (type == "floating" || type == "planar") {
      xml_.fail(e, "joint '" + joint.name + "' has type '" + type +
                       "', which cubsim does not support; use revolute, continuous, prismatic or "
                       "fixed (a free-floating robot is base=\"free\" in the world file)");
    }
    std::optional<int> code = joint_type(type);
    if (!code) {
      xml_.fail(e, "joint '" + joint.name + "' has unknown type '" + type +
                       "'; use revolute, continuous, prismatic or fixed");
    }
    joint.type = *code;
    joint.origin = read_origin(e);
    joint.parent = link_reference(e, "parent", joint.name);
    joint.child = link_reference(e, "child", joint.name);
    read_axis(e, joint);
    read_limits(e, joint);
    if (const XMLElement* dynamics = e.FirstChildElement("dynamics")) {
      joint.damping = xml_.number_or(*dynamics, "damping", 0);
      joint.friction = xml_.number_or(*dynamics, "friction", 0);
      if (joint.damping < 0 || joint.friction < 0) {
        xml_.fail(*dynamics, "damping and friction of joint '" + joint.name + "' must be >= 0");
      }
    }
    model_.joints.push_back(std::move(joint));
  }

  std::string link_reference(const XMLElement& joint, const char* role, const std::string& name) {
    const XMLElement* e = joint.FirstChildElement(role);
    if (e == nullptr) {
      xml_.fail(joint, "joint '" + name + "' needs <" + role + " link=\"...\"/>");
    }
    return xml_.required_text(*e, "link", "name the " + std::string(role) + " link");
  }

  void read_axis(const XMLElement& e, Joint& joint) {
    const XMLElement* axis = e.FirstChildElement("axis");
    if (axis == nullptr) return;  // URDF's default: x
    const Eigen::Vector3d value = xml_.vector3_or(*axis, "xyz", Eigen::Vector3d::UnitX());
    if (value.norm() < 1e-12) {
      xml_.fail(*axis,
                "joint '" + joint.name + "' has a zero axis; give a direction such as \"0 0 1\"");
    }
    joint.axis = value.normalized();
  }

  void read_limits(const XMLElement& e, Joint& joint) {
    const bool needs_range =
        joint.type == CUBSIM_JOINT_REVOLUTE || joint.type == CUBSIM_JOINT_PRISMATIC;
    const XMLElement* limit = e.FirstChildElement("limit");
    if (limit == nullptr) {
      if (needs_range) {
        xml_.fail(e, "joint '" + joint.name +
                         "' is revolute or prismatic and needs <limit lower= upper= effort= "
                         "velocity=/> (or make it continuous)");
      }
      return;
    }
    joint.effort = xml_.number_or(*limit, "effort", 0);
    joint.velocity = xml_.number_or(*limit, "velocity", 0);
    if (!needs_range) return;
    joint.has_limits = true;
    joint.lower = require_limit(*limit, "lower", joint.name);
    joint.upper = require_limit(*limit, "upper", joint.name);
    if (joint.lower > joint.upper) {
      xml_.fail(*limit, "joint '" + joint.name + "' has lower > upper; swap them");
    }
  }

  double require_limit(const XMLElement& limit, const char* name, const std::string& joint) {
    std::optional<double> value = xml_.number(limit, name);
    if (!value) {
      xml_.fail(limit, "<limit> of joint '" + joint + "' needs " + name + "=\"...\" (rad or m)");
    }
    return *value;
  }

  void check_tree(const XMLElement& robot_element) {
    std::map<std::string, const Joint*> parent_joint;
    for (const Joint& joint : model_.joints) {
      for (const std::string* link : {&joint.parent, &joint.child}) {
        if (!link_names_.count(*link)) {
          throw LoadError(joint.where, "joint '" + joint.name + "' refers to link '" + *link +
                                           "', which does not exist; define the link or fix "
                                           "the name");
        }
      }
      if (joint.parent == joint.child) {
        throw LoadError(joint.where,
                        "joint '" + joint.name + "' connects link '" + joint.child + "' to itself");
      }
      auto [it, inserted] = parent_joint.emplace(joint.child, &joint);
      if (!inserted) {
        throw LoadError(joint.where, "link '" + joint.child + "' already has parent joint '" +
                                         it->second->name + "' (" + it->second->where.str() +
                                         "); a URDF is a tree, kinematic loops are not allowed");
      }
    }
    std::vector<const Link*> roots;
    for (const Link& link : model_.links) {
      if (!parent_joint.count(link.name)) roots.push_back(&link);
    }
    if (roots.empty()) {
      xml_.fail(robot_element, "robot '" + model_.name +
                                   "' has no root link (every link has a parent): the joints "
                                   "form a kinematic loop");
    }
    if (roots.size() > 1) {
      throw LoadError(roots[1]->where, "robot '" + model_.name + "' has several root links ('" +
                                           roots[0]->name + "' and '" + roots[1]->name +
                                           "'); connect every link to one tree with joints");
    }
    model_.root_link = roots.front()->name;
    check_all_reachable(parent_joint);
  }

  // With one root and one parent per link, a link that cannot reach the root sits on a loop.
  void check_all_reachable(const std::map<std::string, const Joint*>& parent_joint) {
    for (const Joint& joint : model_.joints) {
      std::string link = joint.child;
      for (size_t hops = 0; link != model_.root_link; ++hops) {
        if (hops > model_.joints.size()) {
          throw LoadError(joint.where, "joint '" + joint.name +
                                           "' is part of a kinematic loop; a URDF is a tree");
        }
        link = parent_joint.at(link)->parent;
      }
    }
  }

  XmlFile xml_;
  RobotModel model_;
  std::map<std::string, Rgba> materials_;
  std::set<std::string> link_names_, joint_names_;
};

}  // namespace

RobotModel load_urdf(const fs::path& file) {
  RobotModel model = UrdfReader(file).read();
  fs::path part_map = file;
  part_map.replace_extension(".parts.xml");
  std::error_code error;
  if (fs::exists(part_map, error)) load_part_map(part_map, model);
  return model;
}

}  // namespace cubsim::host
