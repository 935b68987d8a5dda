#include "port_bus.hpp"

#include <gtest/gtest.h>

#include <cubsim/messages.hpp>

namespace cubsim::host {
namespace {

TEST(PortBus, LatestValueWithSequenceAndStamp) {
  PortBus bus;
  const int32_t out = bus.open("/a/b", CUBSIM_MSG_VECTOR, CUBSIM_PORT_OUT, "writer");
  const int32_t in = bus.open("/a/b", CUBSIM_MSG_VECTOR, CUBSIM_PORT_IN, "reader");
  EXPECT_EQ(out, in);
  EXPECT_EQ(bus.read(in), nullptr);

  for (int i = 1; i <= 3; ++i) {
    const Vector v{{double(i), 2.0 * i}, {"x", "y"}};
    const auto view = v.view();
    bus.publish(out, &view.c, 0.5 * i);
  }
  const cubsim_message* m = bus.read(in);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->sequence, 3u);
  EXPECT_DOUBLE_EQ(m->stamp, 1.5);
  const Vector got = Vector::from(*static_cast<const cubsim_vector*>(m->payload));
  EXPECT_EQ(got.values, (std::vector<double>{3, 6}));
  EXPECT_EQ(got.names, (std::vector<std::string>{"x", "y"}));
}

// A camera asks this before rendering a view: nobody reading and nothing recording means skip it.
TEST(PortBus, CountsReadersAndTheRecorderOfImagePorts) {
  PortBus bus;
  const int32_t image = bus.open("/cam/wide", CUBSIM_MSG_IMAGE, CUBSIM_PORT_OUT, "camera");
  const int32_t vector = bus.open("/v", CUBSIM_MSG_VECTOR, CUBSIM_PORT_OUT, "writer");
  EXPECT_EQ(bus.readers(image), 0);
  bus.open("/v", CUBSIM_MSG_VECTOR, CUBSIM_PORT_IN, "a");
  bus.open("/v", CUBSIM_MSG_VECTOR, CUBSIM_PORT_IN, "b");
  bus.open("/v", CUBSIM_MSG_VECTOR, CUBSIM_PORT_IN, "a");  // a hot swap reopens: still one
  EXPECT_EQ(bus.readers(vector), 2);
  bus.images_recorded = true;
  EXPECT_EQ(bus.readers(image), 1);
  EXPECT_EQ(bus.readers(vector), 2);  // only image ports are recorded
  EXPECT_EQ(bus.readers(99), -1);
  EXPECT_EQ(bus.readers(-1), -1);
}

TEST(PortBus, PublishCopiesThePayload) {
  PortBus bus;
  const int32_t port = bus.open("/img", CUBSIM_MSG_IMAGE, CUBSIM_PORT_OUT, "camera");
  Image image;
  image.width = 2;
  image.height = 2;
  image.channels = 3;
  image.pixels.assign(12, 7);
  {
    const auto view = image.view();
    bus.publish(port, &view.c, 0);
  }
  image.pixels.assign(12, 99);  // the publisher reuses its buffer at once
  const auto* c = static_cast<const cubsim_image*>(bus.read(port)->payload);
  EXPECT_EQ(c->pixels[0], 7);
  EXPECT_EQ(c->pixels[11], 7);
}

TEST(PortBus, RefusesAnotherTypeOnTheSameName) {
  PortBus bus;
  bus.open("/x", CUBSIM_MSG_VECTOR, CUBSIM_PORT_OUT, "a");
  try {
    bus.open("/x", CUBSIM_MSG_IMAGE, CUBSIM_PORT_IN, "b");
    FAIL() << "expected a type clash";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "port /x carries vector messages; b opened it for image");
  }
}

TEST(PortBus, RefusesMalformedNamesAndUndersizedStructs) {
  PortBus bus;
  EXPECT_THROW(bus.open("no_slash", CUBSIM_MSG_TEXT, CUBSIM_PORT_OUT, "a"), std::invalid_argument);
  EXPECT_THROW(bus.open("/trailing/", CUBSIM_MSG_TEXT, CUBSIM_PORT_OUT, "a"),
               std::invalid_argument);
  EXPECT_THROW(bus.open("/x", 42, CUBSIM_PORT_OUT, "a"), std::invalid_argument);
  const int32_t port = bus.open("/t", CUBSIM_MSG_TEXT, CUBSIM_PORT_OUT, "a");
  cubsim_text old_struct{4, 0, nullptr};  // a size smaller than the ABI's struct
  EXPECT_THROW(bus.publish(port, &old_struct, 0), std::invalid_argument);
  EXPECT_THROW(bus.publish(port, nullptr, 0), std::invalid_argument);
  EXPECT_THROW(bus.publish(port + 1, &old_struct, 0), std::invalid_argument);
}

TEST(PortBus, CopiesContactsAndPoses) {
  PortBus bus;
  const int32_t contacts = bus.open("/c", CUBSIM_MSG_CONTACTS, CUBSIM_PORT_OUT, "physics");
  Contacts msg;
  msg.contacts.push_back({"box", "", {1, 2, 3}, {0, 0, 1}, 0.01, 4.5});
  {
    const auto view = msg.view();
    bus.publish(contacts, &view.c, 0);
  }
  msg.contacts.clear();
  const Contacts got =
      Contacts::from(*static_cast<const cubsim_contacts*>(bus.read(contacts)->payload));
  ASSERT_EQ(got.contacts.size(), 1u);
  EXPECT_EQ(got.contacts[0].body_a, "box");
  EXPECT_EQ(got.contacts[0].body_b, "");
  EXPECT_DOUBLE_EQ(got.contacts[0].normal_force, 4.5);
}

}  // namespace
}  // namespace cubsim::host
