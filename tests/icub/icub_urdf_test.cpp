// robots/icub.urdf and robots/icub.parts.xml as files: counts, masses and the part map's
// agreement with the URDF, read with TinyXML2 independently of the host's loader.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

namespace {

const std::string kUrdf = std::string(ROBOTS_DIR) + "/icub.urdf";
const std::string kParts = std::string(ROBOTS_DIR) + "/icub.parts.xml";

// The thesis's body tables (kg): legs, torso, head, arms; the hands' 19 phalanx cylinders are
// 0.02 kg each instead of the tables' 0.2 (robots/README.md says why).
constexpr double kPhalanxMass = 0.02;
double table_mass() {
  const double leg = 0.08185 + 0.59285 + 0.14801 + 0.95262 + 0.79206 + 1.5304 + 1.5304 + 0.32708;
  const double torso = 0.20297 + 3.623 + 0.91179 + 0.45165 + 2 * 1.8388;
  const double head = 0.28252 + 0.1 + 0.13913 + 3 * 0.1562 + 0.01 + 2 * 0.0278 + 0.0059678 + 0.11 +
                      0.0387 + 0.0234 + 0.0387 + 2 * 0.0234;
  const double arm = 0.48278 + 0.20779 + 1.1584 + 0.48774 + 0.19099 + 19 * kPhalanxMass;
  return 2 * leg + torso + head + 2 * arm;
}

struct Urdf {
  tinyxml2::XMLDocument doc;
  std::map<std::string, const tinyxml2::XMLElement*> links, joints;
  Urdf() {
    EXPECT_EQ(doc.LoadFile(kUrdf.c_str()), tinyxml2::XML_SUCCESS);
    const auto* robot = doc.FirstChildElement("robot");
    for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
      links[e->Attribute("name")] = e;
    for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
      joints[e->Attribute("name")] = e;
  }
};

TEST(IcubUrdf, HasOneRevoluteJointPerHinge) {
  Urdf urdf;
  // head 6 + torso 3 + arms 2 x (7 + 18 hand hinges) + legs 2 x 6
  EXPECT_EQ(urdf.joints.size(), 71u);
  EXPECT_EQ(urdf.links.size(), 72u);
  for (const auto& [name, joint] : urdf.joints) {
    EXPECT_STREQ(joint->Attribute("type"), "revolute") << name;
    const auto* limit = joint->FirstChildElement("limit");
    ASSERT_NE(limit, nullptr) << name;
    EXPECT_LT(limit->DoubleAttribute("lower"), limit->DoubleAttribute("upper")) << name;
    EXPECT_GT(limit->DoubleAttribute("effort"), 0) << name;
    EXPECT_GT(limit->DoubleAttribute("velocity"), 0) << name;
  }
  EXPECT_TRUE(urdf.joints.count("l_eye_yaw") && urdf.joints.count("r_eye_yaw"));
}

TEST(IcubUrdf, MassMatchesTheBodyTables) {
  Urdf urdf;
  double total = 0;
  for (const auto& [name, link] : urdf.links) {
    const auto* inertial = link->FirstChildElement("inertial");
    ASSERT_NE(inertial, nullptr) << name;
    const double mass = inertial->FirstChildElement("mass")->DoubleAttribute("value");
    EXPECT_GT(mass, 0) << name;
    const auto* i = inertial->FirstChildElement("inertia");
    const double ixx = i->DoubleAttribute("ixx"), iyy = i->DoubleAttribute("iyy"),
                 izz = i->DoubleAttribute("izz");
    // A physical inertia: positive and obeying the triangle inequality.
    EXPECT_GT(ixx, 0) << name;
    EXPECT_LE(ixx, iyy + izz + 1e-12) << name;
    EXPECT_LE(iyy, ixx + izz + 1e-12) << name;
    EXPECT_LE(izz, ixx + iyy + 1e-12) << name;
    total += mass;
  }
  // Four connector links (elbow and wrist, 0.2 kg each) carry hinges the tables have no body for.
  EXPECT_NEAR(total, table_mass() + 4 * 0.2, 1e-3);
}

TEST(IcubUrdf, EyesAre68mmApart) {
  Urdf urdf;
  auto y_of = [&](const char* joint) {
    double xyz[3];
    std::sscanf(urdf.joints.at(joint)->FirstChildElement("origin")->Attribute("xyz"), "%lf %lf %lf",
                &xyz[0], &xyz[1], &xyz[2]);
    return xyz[1];
  };
  EXPECT_NEAR(y_of("l_eye_yaw") - y_of("r_eye_yaw"), 0.068, 1e-9);
}

TEST(IcubPartMap, SixPartsOf53MotorsOnUrdfJoints) {
  Urdf urdf;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(kParts.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, int> motors;
  std::set<std::string> driven;
  const auto* root = doc.FirstChildElement("parts");
  for (auto* part = root->FirstChildElement("part"); part;
       part = part->NextSiblingElement("part")) {
    for (auto* m = part->FirstChildElement("motor"); m; m = m->NextSiblingElement("motor")) {
      ++motors[part->Attribute("name")];
      if (const char* joint = m->Attribute("joint")) driven.insert(joint);
      for (auto* d = m->FirstChildElement("drive"); d; d = d->NextSiblingElement("drive")) {
        driven.insert(d->Attribute("joint"));
        EXPECT_TRUE(m->Attribute("lower") && m->Attribute("upper")) << m->Attribute("name");
      }
    }
  }
  const std::map<std::string, int> expected = {{"head", 6},      {"torso", 3},
                                               {"left_arm", 16}, {"right_arm", 16},
                                               {"left_leg", 6},  {"right_leg", 6}};
  EXPECT_EQ(motors, expected);
  for (const auto& joint : driven) EXPECT_TRUE(urdf.joints.count(joint)) << joint;
  EXPECT_EQ(driven.size(), urdf.joints.size()) << "every hinge is driven by some motor";
  int touch = 0, cameras = 0, imus = 0;
  for (auto* s = root->FirstChildElement("sensor"); s; s = s->NextSiblingElement("sensor")) {
    const std::string type = s->Attribute("type");
    touch += type == "touch";
    cameras += type == "camera";
    imus += type == "imu";
    EXPECT_TRUE(urdf.links.count(s->Attribute("link"))) << s->Attribute("name");
  }
  EXPECT_EQ(touch, 12);
  EXPECT_EQ(cameras, 2);
  EXPECT_EQ(imus, 1);
}

}  // namespace
