// Eye-tracker addresses: the one parser of "pupil://HOST[:PORT]" refuses what
// ZeroMQ's connect cannot take, and a bad endpoint that reaches the worker
// anyway makes the device lost instead of ending the process.

#include <gtest/gtest.h>

#include <stdexcept>

#include "devices/pupil_address.h"
#include "devices/pupil_source.h"
#include "tests/devices/support_wait.h"

using namespace eiha::devices;
using eiha::devices::testing::waitForState;

namespace {

std::string problemOf(const std::string& address) {
  try {
    parsePupilAddress(address);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return {};
}

}  // namespace

TEST(PupilAddress, HostAndPortAreRead) {
  const PupilConfig named = parsePupilAddress("pupil://lab-pc.local:50021/");
  EXPECT_EQ(named.host, "lab-pc.local");
  EXPECT_EQ(named.remotePort, 50021);
  const PupilConfig byDefault = parsePupilAddress("pupil://192.168.1.20");
  EXPECT_EQ(byDefault.host, "192.168.1.20");
  EXPECT_EQ(byDefault.remotePort, 50020);  // Pupil Remote's default port
  EXPECT_EQ(parsePupilAddress("pupil://lab_pc:1").remotePort, 1);
  EXPECT_EQ(parsePupilAddress("pupil://localhost:65535").remotePort, 65535);
}

TEST(PupilAddress, WhatZeroMqCannotConnectToIsRefusedWithTheReason) {
  EXPECT_EQ(problemOf("pupil://lab pc"), "host \"lab pc\" contains a space (a host name or IPv4 address only) in "
                                         "\"pupil://lab pc\"");
  EXPECT_EQ(problemOf("pupil://a/b"), "host \"a/b\" contains '/' (a host name or IPv4 address only) in \"pupil://a/b\"");
  EXPECT_EQ(problemOf("pupil://*:50020"), "host \"*\" contains '*' (a host name or IPv4 address only) in "
                                          "\"pupil://*:50020\"");
  EXPECT_EQ(problemOf("pupil://a..b"), "empty label in host \"a..b\" in \"pupil://a..b\"");
  EXPECT_EQ(problemOf("pupil://-lab"), "a label of host \"-lab\" starts or ends with '-' in \"pupil://-lab\"");
  EXPECT_EQ(problemOf("pupil://:50020"), "no host in \"pupil://:50020\" (pupil://HOST[:PORT])");
  EXPECT_EQ(problemOf("pupil://127.0.0.1:99999"), "bad port \"99999\" in \"pupil://127.0.0.1:99999\" (1..65535)");
  EXPECT_EQ(problemOf("pupil://127.0.0.1:0"), "bad port \"0\" in \"pupil://127.0.0.1:0\" (1..65535)");
  EXPECT_EQ(problemOf("pupil://127.0.0.1:+80"), "bad port \"+80\" in \"pupil://127.0.0.1:+80\" (1..65535)");
  EXPECT_EQ(problemOf("pupil://127.0.0.1:"), "bad port \"\" in \"pupil://127.0.0.1:\" (1..65535)");
  EXPECT_EQ(problemOf("tcp://127.0.0.1"), "\"tcp://127.0.0.1\" is not an eye-tracker address (pupil://HOST[:PORT])");
  EXPECT_EQ(problemOf("pupil://" + std::string(254, 'a')), "host name longer than 253 characters in \"pupil://" +
                                                               std::string(254, 'a') + "\"");
}

TEST(PupilAddress, AnEndpointZeroMqRefusesMakesTheDeviceLostNotTheProcessEnd) {
  // Built without the parser, as a config from elsewhere could be: ZeroMQ's
  // connect throws for "tcp://lab pc:50020" on the eye-tracker thread.
  PupilConfig config;
  config.host = "lab pc";
  config.requestTimeout_ms = 200;
  PupilSource source(config);
  source.start(SessionClock());
  ASSERT_TRUE(waitForState(source, DeviceState::Lost, 10000)) << deviceStateName(source.state());
  EXPECT_EQ(source.lastReason().rfind("connecting to Pupil Capture failed: cannot connect to Pupil Remote at "
                                      "tcp://lab pc:50020: ",
                                      0),
            0u)
      << source.lastReason();
  source.stop();
  EXPECT_EQ(source.state(), DeviceState::Stopped);
}
