// World files (XML) into a WorldSpec; every robot they name is loaded too.
#include <cubsim/cubsim.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "world_spec.hpp"
#include "xml_reading.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

const char* const kWorldChildren = "<physics>, <light>, <robot>, <object>, <plugins>";

class WorldReader {
 public:
  explicit WorldReader(const fs::path& file) : xml_(file, "world file") {}

  WorldSpec read() {
    const XMLElement& root = xml_.root_named("world");
    read_world_attributes(root);
    world_.physics = default_physics(root);
    bool has_physics = false;
    for (const XMLElement* e = root.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "physics") {
        if (has_physics) xml_.fail(*e, "a world has at most one <physics> element");
        has_physics = true;
        read_physics(*e);
      } else if (tag == "light") {
        world_.lights.push_back(read_light(*e));
      } else if (tag == "robot") {
        world_.robots.push_back(read_robot(*e));
      } else if (tag == "object") {
        world_.objects.push_back(read_object(*e));
      } else if (tag == "plugins") {
        read_plugins(*e);
      } else {
        xml_.fail_unknown_element(*e, kWorldChildren);
      }
    }
    claim_instance(world_.physics.instance, root);
    for (const PluginSpec& plugin : world_.plugins) claim_instance(plugin.instance, plugin.where);
    return std::move(world_);
  }

 private:
  void read_world_attributes(const XMLElement& root) {
    xml_.allow_attributes(root, {"name", "seed", "gravity", "ground", "duration"});
    world_.file = xml_.path();
    world_.name = xml_.text(root, "name").value_or(xml_.path().stem().stem().string());
    if (auto seed = xml_.text(root, "seed")) world_.seed = parse_seed(root, *seed);
    const Eigen::Vector3d gravity = xml_.vector3_or(root, "gravity", {0, 0, -9.81});
    world_.gravity = {gravity.x(), gravity.y(), gravity.z()};
    world_.ground_plane = xml_.boolean_or(root, "ground", true);
    if (auto duration = xml_.number(root, "duration")) {
      if (!(*duration > 0))
        xml_.fail(root, "duration=\"" + std::to_string(*duration) +
                            "\" must be a positive number of seconds of sim time");
      world_.duration = *duration;
    }
  }

  uint64_t parse_seed(const XMLElement& e, const std::string& text) {
    uint64_t seed = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
      xml_.fail(e, "seed=\"" + text + "\" is not a whole number >= 0; write e.g. seed=\"7\"");
    }
    return seed;
  }

  PluginSpec default_physics(const XMLElement& root) {
    PluginSpec physics;
    physics.instance = "physics";
    physics.plugin = "physics_ode";
    physics.where = xml_.where(root);
    return physics;
  }

  void read_physics(const XMLElement& e) {
    PluginSpec& physics = world_.physics;
    physics.where = xml_.where(e);
    physics.plugin = xml_.text(e, "plugin").value_or("physics_ode");
    physics.instance = xml_.text(e, "instance").value_or("physics");
    if (auto library = xml_.text(e, "library")) physics.library = resolve(*library);
    world_.step = xml_.number_or(e, "step", world_.step);
    if (world_.step <= 0) xml_.fail(e, "step must be > 0 seconds, e.g. step=\"0.001\"");
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "plugin" || name == "instance" || name == "library" || name == "step") continue;
      physics.params[name] = {a->Value(), xml_.where(e)};
    }
    read_params(e, physics);
  }

  void read_params(const XMLElement& e, PluginSpec& plugin) {
    for (const XMLElement* p = e.FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (std::string_view(p->Name()) != "param") xml_.fail_unknown_element(*p, "<param>");
      xml_.allow_attributes(*p, {"name", "value"});
      const std::string name = xml_.required_text(*p, "name", "name the parameter");
      if (!p->Attribute("value"))
        xml_.fail(*p, "<param name=\"" + name + "\"> needs value=\"...\"");
      if (!plugin.params.emplace(name, ParamValue{p->Attribute("value"), xml_.where(*p)}).second) {
        xml_.fail(*p, "parameter '" + name + "' of '" + plugin.instance + "' is given twice");
      }
    }
  }

  LightSpec read_light(const XMLElement& e) {
    xml_.allow_attributes(e, {"position", "color", "directional"});
    LightSpec light;
    light.where = xml_.where(e);
    const Eigen::Vector3d position = xml_.vector3_or(e, "position", {0, 0, 10});
    light.position = {position.x(), position.y(), position.z()};
    const Eigen::Vector3d rgb = xml_.vector3_or(e, "color", {1, 1, 1});
    for (int i = 0; i < 3; ++i) {
      if (rgb[i] < 0 || rgb[i] > 1) xml_.fail(e, "light color components must lie in 0..1");
      light.rgb[i] = static_cast<float>(rgb[i]);
    }
    light.directional = xml_.boolean_or(e, "directional", false);
    return light;
  }

  Transform read_pose(const XMLElement& e) {
    Transform pose;
    pose.position = xml_.vector3_or(e, "xyz", Eigen::Vector3d::Zero());
    pose.rotation = rotation_from_rpy(xml_.vector3_or(e, "rpy", Eigen::Vector3d::Zero()));
    return pose;
  }

  fs::path resolve(const std::string& path) const {
    fs::path result(path);
    if (result.is_relative()) result = xml_.path().parent_path() / result;
    return result.lexically_normal();
  }

  RobotSpec read_robot(const XMLElement& e) {
    xml_.allow_attributes(e, {"name", "urdf", "xyz", "rpy", "base", "joints"});
    RobotSpec robot;
    robot.where = xml_.where(e);
    const std::string urdf = xml_.required_text(e, "urdf", "give the robot's URDF file");
    robot.urdf = resolve(urdf);
    std::error_code error;
    if (!fs::is_regular_file(robot.urdf, error)) {
      xml_.fail(e, "URDF file '" + urdf + "' not found (looked for " + robot.urdf.string() +
                       "); paths are relative to the world file's folder");
    }
    robot.model = load_urdf(robot.urdf);
    robot.name = xml_.text(e, "name").value_or(robot.model.name);
    claim_model_name(robot.name, e);
    robot.pose = read_pose(e);
    const std::string base = xml_.text(e, "base").value_or("fixed");
    if (base != "fixed" && base != "free") {
      xml_.fail(e, "base=\"" + base +
                       "\" is not fixed or free; write base=\"fixed\" (bolted to the world) or "
                       "base=\"free\"");
    }
    robot.fixed_base = base == "fixed";
    if (auto joints = xml_.text(e, "joints"))
      robot.initial_positions = read_initial(e, *joints, robot);
    return robot;
  }

  // joints="neck_pitch=-0.5 eyes_tilt=-0.2": where the robot's joints start, in rad (or m).
  std::map<std::string, double> read_initial(const XMLElement& e, const std::string& text,
                                             const RobotSpec& robot) {
    std::map<std::string, double> positions;
    std::istringstream items(text);
    std::string item;
    while (items >> item) {
      const auto equals = item.find('=');
      const std::string name = item.substr(0, equals);
      const Joint* joint = robot.model.find_joint(name);
      if (equals == std::string::npos || joint == nullptr || joint->type == CUBSIM_JOINT_FIXED)
        xml_.fail(e, "joints=\"... " + item +
                         " ...\": write JOINT=POSITION for a movable joint "
                         "of " +
                         robot.urdf.filename().string() + ", e.g. joints=\"" +
                         first_movable(robot) + "=0.3\"");
      const std::string value = item.substr(equals + 1);
      char* end = nullptr;
      const double q = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(q))
        xml_.fail(e, "joint '" + name + "': '" + value + "' is not a number (rad, or m)");
      if (joint->has_limits && (q < joint->lower || q > joint->upper))
        xml_.fail(e, "joint '" + name + "' = " + value + " is outside its limits [" +
                         std::to_string(joint->lower) + ", " + std::to_string(joint->upper) + "]");
      positions[name] = q;
    }
    return positions;
  }

  static std::string first_movable(const RobotSpec& robot) {
    for (const Joint& j : robot.model.joints)
      if (j.type != CUBSIM_JOINT_FIXED) return j.name;
    return "joint";
  }

  ObjectSpec read_object(const XMLElement& e) {
    ObjectSpec object;
    object.where = xml_.where(e);
    object.name = xml_.required_text(e, "name", "name the object");
    read_object_surface(e, object);
    if (xml_.text(e, "shape")) {
      object.geoms.push_back(read_solid(e, object.name, object_attributes()));
      object.geoms.back().rgba = object.rgba;
    } else {
      read_compound(e, object);
    }
    claim_model_name(object.name, e);
    object.pose = read_pose(e);
    object.is_static = xml_.boolean_or(e, "static", false);
    std::optional<double> mass = xml_.number(e, "mass");
    if (!object.is_static && !mass) {
      xml_.fail(e, "dynamic object '" + object.name +
                       "' needs mass=\"kg\" (or static=\"true\" for one that never moves)");
    }
    object.mass = mass.value_or(0);
    if (mass && (object.mass <= 0 && !object.is_static)) {
      xml_.fail(e, "object '" + object.name + "' needs a mass > 0 kg");
    }
    return object;
  }

  // <object name=.. xyz=.. mass=..> <geom shape=.. xyz=.. rpy=.. color=../> ... </object>
  void read_compound(const XMLElement& e, ObjectSpec& object) {
    xml_.allow_attributes(e, {"name", "xyz", "rpy", "mass", "color", "static", "mu", "bounce"});
    for (const XMLElement* g = e.FirstChildElement(); g; g = g->NextSiblingElement()) {
      if (std::string(g->Name()) != "geom")
        xml_.fail(*g, "<" + std::string(g->Name()) + "> inside <object>; only <geom> may be here");
      ObjectGeom geom = read_solid(*g, object.name, geom_attributes());
      geom.origin = read_pose(*g);
      geom.rgba = object.rgba;
      if (auto colour = read_colour(*g)) geom.rgba = *colour;
      object.geoms.push_back(geom);
    }
    if (object.geoms.empty())
      xml_.fail(e, "object '" + object.name +
                       "' has no shape: give shape=\"box|sphere|cylinder\" or <geom> children");
  }

  // Attributes an <object> with shape= and a <geom> may carry besides the shape's sizes.
  static std::vector<std::string_view> object_attributes() {
    return {"name", "shape", "xyz", "rpy", "mass", "color", "static", "mu", "bounce"};
  }
  static std::vector<std::string_view> geom_attributes() {
    return {"shape", "xyz", "rpy", "color"};
  }

  // The shape and sizes of an <object> or a <geom>; `allowed` are its other attributes.
  ObjectGeom read_solid(const XMLElement& e, const std::string& object,
                        std::vector<std::string_view> allowed) {
    const std::string shape =
        xml_.required_text(e, "shape", "use shape=\"box\", \"sphere\" or \"cylinder\"");
    if (shape == "box") allowed.push_back("size");
    if (shape == "sphere" || shape == "cylinder") allowed.push_back("radius");
    if (shape == "cylinder") allowed.push_back("length");
    xml_.allow_attributes(e, allowed);
    ObjectGeom solid;
    Geometry& geometry = solid.geometry;
    size_t used = 1;
    if (shape == "box") {
      geometry.shape = CUBSIM_SHAPE_BOX;
      std::optional<std::vector<double>> size = xml_.numbers(e, "size", 3);
      if (!size) xml_.fail(e, "box of '" + object + "' needs size=\"x y z\" in metres");
      std::copy(size->begin(), size->end(), geometry.dims.begin());
      used = 3;
    } else if (shape == "sphere") {
      geometry.shape = CUBSIM_SHAPE_SPHERE;
      geometry.dims[0] = xml_.required_number(e, "radius");
    } else if (shape == "cylinder") {
      geometry.shape = CUBSIM_SHAPE_CYLINDER;
      geometry.dims[0] = xml_.required_number(e, "radius");
      geometry.dims[1] = xml_.required_number(e, "length");
      used = 2;
    } else {
      xml_.fail(e, "unknown shape '" + shape + "'; use box, sphere or cylinder");
    }
    for (size_t i = 0; i < used; ++i) {
      if (!(geometry.dims[i] > 0)) xml_.fail(e, "object '" + object + "' sizes must be > 0 m");
    }
    return solid;
  }

  std::optional<std::array<float, 4>> read_colour(const XMLElement& e) {
    auto colour = xml_.numbers(e, "color", 3, 4);
    if (!colour) return std::nullopt;
    std::array<float, 4> rgba{0, 0, 0, 1};
    for (size_t i = 0; i < colour->size(); ++i) {
      if ((*colour)[i] < 0 || (*colour)[i] > 1) xml_.fail(e, "color components must lie in 0..1");
      rgba[i] = static_cast<float>((*colour)[i]);
    }
    return rgba;
  }

  void read_object_surface(const XMLElement& e, ObjectSpec& object) {
    if (auto colour = read_colour(e)) object.rgba = *colour;
    object.mu = xml_.number_or(e, "mu", -1);
    if (xml_.text(e, "mu") && object.mu < 0) xml_.fail(e, "mu must be >= 0");
    object.bounce = xml_.number_or(e, "bounce", -1);
    if (xml_.text(e, "bounce") && (object.bounce < 0 || object.bounce > 1)) {
      xml_.fail(e, "bounce must lie in 0..1");
    }
  }

  void read_plugins(const XMLElement& e) {
    xml_.allow_attributes(e, {});
    for (const XMLElement* p = e.FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (std::string_view(p->Name()) != "plugin") xml_.fail_unknown_element(*p, "<plugin>");
      world_.plugins.push_back(read_plugin(*p));
    }
  }

  PluginSpec read_plugin(const XMLElement& e) {
    xml_.allow_attributes(e, {"name", "instance", "rate", "library"});
    PluginSpec plugin;
    plugin.where = xml_.where(e);
    plugin.plugin = xml_.required_text(e, "name", "give the plugin's name, e.g. name=\"logger\"");
    plugin.instance = xml_.text(e, "instance").value_or(plugin.plugin);
    if (auto library = xml_.text(e, "library")) plugin.library = resolve(*library);
    plugin.rate_hz = xml_.number_or(e, "rate", 0);
    if (plugin.rate_hz < 0) xml_.fail(e, "rate must be >= 0 Hz (0: every physics step)");
    read_params(e, plugin);
    return plugin;
  }

  void claim_model_name(const std::string& name, const XMLElement& e) {
    if (!model_names_.insert(name).second) {
      xml_.fail(e, "duplicate robot or object name '" + name + "'; every name must be unique");
    }
  }

  void claim_instance(const std::string& instance, const XMLElement& e) {
    claim_instance(instance, xml_.where(e));
  }
  void claim_instance(const std::string& instance, const SourceLocation& where) {
    if (!instance_names_.insert(instance).second) {
      throw LoadError(where, "duplicate plugin instance '" + instance +
                                 "'; give one of them instance=\"another_name\"");
    }
  }

  XmlFile xml_;
  WorldSpec world_;
  std::set<std::string> model_names_, instance_names_;
};

PluginSpec* find_instance(WorldSpec& world, const std::string& instance) {
  if (world.physics.instance == instance) return &world.physics;
  for (PluginSpec& plugin : world.plugins) {
    if (plugin.instance == instance) return &plugin;
  }
  return nullptr;
}

}  // namespace

WorldSpec load_world(const fs::path& file) {
  return WorldReader(file).read();
}

void apply_override(WorldSpec& world, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0};
  const size_t equals = assignment.find('=');
  const size_t dot = assignment.find('.');
  if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= equals) {
    throw LoadError(where, "expected INSTANCE.PARAM=VALUE, e.g. physics.step=0.002");
  }
  const std::string instance = assignment.substr(0, dot);
  const std::string name = assignment.substr(dot + 1, equals - dot - 1);
  const std::string value = assignment.substr(equals + 1);
  PluginSpec* plugin = find_instance(world, instance);
  if (plugin == nullptr) {
    std::string known = world.physics.instance;
    for (const PluginSpec& p : world.plugins) known += ", " + p.instance;
    throw LoadError(where, "no plugin instance '" + instance + "' in " + world.file.string() +
                               "; instances: " + known);
  }
  if (plugin == &world.physics && name == "step") {
    ParsedNumbers step = parse_numbers(value);
    if (!step.problem.empty() || step.values.size() != 1 || step.values[0] <= 0) {
      throw LoadError(where, "the physics step must be one number > 0 (seconds)");
    }
    world.step = step.values[0];
    return;
  }
  plugin->params[name] = {value, where};
}

}  // namespace cubsim::host
