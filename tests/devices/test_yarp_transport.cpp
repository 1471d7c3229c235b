// The name server client and the tcp carrier against the in-test YARP peer on 127.0.0.1.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "devices/yarp/yarp_connection.h"
#include "devices/yarp/yarp_name_client.h"
#include "tests/devices/support_yarp_peer.h"

using namespace eiha::devices::yarp;
using namespace eiha::devices::testing;

namespace {

YarpNameServerAddress local(int port) { return {"127.0.0.1", port}; }

YarpError::Kind kindOf(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const YarpError& error) {
    if (message) *message = error.what();
    return error.kind();
  }
  ADD_FAILURE() << "no YarpError";
  return YarpError::Kind::Malformed;
}

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST(YarpNameClient, QueriesARegisteredPort) {
  PeerNameServer names;
  names.add("/icub/head/rpc:i", 10002);
  YarpNameClient client(local(names.port()));
  const YarpContact contact = client.query("/icub/head/rpc:i");
  EXPECT_EQ(contact.name, "/icub/head/rpc:i");
  EXPECT_EQ(contact.host, "127.0.0.1");
  EXPECT_EQ(contact.port, 10002);
  EXPECT_EQ(contact.carrier, "tcp");
  EXPECT_EQ(names.lines().back(), "NAME_SERVER query /icub/head/rpc:i");
}

TEST(YarpNameClient, AnUnknownPortIsReportedByName) {
  PeerNameServer names;
  YarpNameClient client(local(names.port()));
  std::string message;
  EXPECT_EQ(kindOf([&] { client.query("/icub/nose/rpc:i"); }, &message), YarpError::Kind::UnknownPort);
  EXPECT_NE(message.find("/icub/nose/rpc:i"), std::string::npos) << message;
}

TEST(YarpNameClient, AnUnreachableNameServerIsReportedWithItsAddress) {
  int port = 0;
  {
    PeerNameServer gone;
    port = gone.port();
  }  // closed: nothing listens there now
  YarpNameClient client(local(port), 500);
  std::string message;
  EXPECT_EQ(kindOf([&] { client.query("/icub/head/rpc:i"); }, &message), YarpError::Kind::Unreachable);
  EXPECT_NE(message.find("yarp://127.0.0.1:" + std::to_string(port)), std::string::npos) << message;
}

TEST(YarpNameClient, RegistersAndUnregistersOwnPorts) {
  PeerNameServer names;
  YarpNameClient client(local(names.port()));
  const YarpContact mine = client.registerPort("/eiha/1/head/rpc");
  EXPECT_EQ(names.lines().back(), "NAME_SERVER register /eiha/1/head/rpc tcp ... ...");
  EXPECT_EQ(mine.port, 20000);  // the peer's first pool port
  EXPECT_EQ(names.registered(), std::vector<std::string>{"/eiha/1/head/rpc"});
  client.unregisterPort("/eiha/1/head/rpc");
  EXPECT_TRUE(names.registered().empty());
}

TEST(YarpNameClient, ParsesAddressesAndRegistrationLines) {
  EXPECT_EQ(parseNameServerAddress("yarp://10.0.0.1:10001").port, 10001);
  EXPECT_EQ(parseNameServerAddress("icub-srv").port, 10000);
  EXPECT_THROW(parseNameServerAddress("yarp://:10000"), std::invalid_argument);
  EXPECT_THROW(parseNameServerAddress("host:99999"), std::invalid_argument);
  const auto c = parseRegistrationLine("registration name /icub/head/rpc:i ip 10.0.0.2 port 10002 type tcp");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->host, "10.0.0.2");
  EXPECT_EQ(c->port, 10002);
  EXPECT_FALSE(parseRegistrationLine("*** end of message"));
}

TEST(YarpNameClient, ReadsTheNameServerFromYarpConf) {
  const auto dir = std::filesystem::temp_directory_path() / ("eiha_yarp_conf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ScopedEnv home("YARP_CONFIG_HOME", dir.string());
  ScopedEnv space("YARP_NAMESPACE", "/root");
  EXPECT_FALSE(nameServerFromConfig().has_value());
  std::ofstream(dir / "yarp.conf") << "10.0.0.1 10000 yarp\n";
  auto found = nameServerFromConfig();
  ASSERT_TRUE(found);
  EXPECT_EQ(found->host, "10.0.0.1");
  EXPECT_EQ(found->port, 10000);
  {
    ScopedEnv icub("YARP_NAMESPACE", "/icub");  // its own file: _icub.conf
    std::ofstream(dir / "_icub.conf") << "10.0.0.9 10010 yarp\n";
    EXPECT_EQ(nameServerFromConfig()->host, "10.0.0.9");
  }
  std::ofstream(dir / "yarp.conf") << "10.0.0.1\n";
  try {
    nameServerFromConfig();
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("yarp.conf:1"), std::string::npos) << error.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(YarpConnection, HandshakesAndRunsAnRpc) {
  PeerNameServer names;
  PeerControlBoard board(names);
  YarpNameClient client(local(names.port()));
  YarpConnection rpc(client.query("/icub/head/rpc:i"), "/eiha/test/head/rpc", YarpDialect::V3, 1000);
  const Bottle reply = rpc.rpc({BottleValue::makeVocab("get"), BottleValue::makeVocab("axes")});
  ASSERT_EQ(reply.size(), 7u);  // [is] [axes] 6 [tsta] seq t [ok]
  EXPECT_TRUE(reply[0].isVocab("is"));
  EXPECT_EQ(reply[2].integer, 6);
  EXPECT_TRUE(reply[6].isVocab("ok"));
  EXPECT_EQ(board.requests(), std::vector<std::string>{"head: get axes"});
}

TEST(YarpConnection, AnAckWithoutAReplyIsTheWrongDialect) {
  PeerNameServer names;
  PeerControlBoard board(names);
  board.setMode(BoardMode::AckOnly);
  YarpConnection rpc(YarpNameClient(local(names.port())).query("/icub/torso/rpc:i"), "/eiha/test/torso/rpc",
                     YarpDialect::V3, 1000);
  std::string message;
  EXPECT_EQ(kindOf(
                [&] {
                  rpc.rpc({BottleValue::makeVocab("get"), BottleValue::makeVocab("axes")});
                },
                &message),
            YarpError::Kind::WrongDialect);
  EXPECT_NE(message.find("--yarp-dialect 4"), std::string::npos) << message;
}

TEST(YarpConnection, AMalformedOrTruncatedReplyIsAnError) {
  PeerNameServer names;
  PeerControlBoard board(names);
  YarpConnection rpc(YarpNameClient(local(names.port())).query("/icub/head/rpc:i"), "/eiha/test/head/rpc",
                     YarpDialect::V3, 300);
  board.setMode(BoardMode::Malformed);
  EXPECT_EQ(kindOf([&] {
              rpc.rpc({BottleValue::makeVocab("get"), BottleValue::makeVocab("axes")});
            }),
            YarpError::Kind::Malformed);
  YarpConnection rpc2(YarpNameClient(local(names.port())).query("/icub/head/rpc:i"), "/eiha/test/head/rpc2",
                      YarpDialect::V3, 300);
  board.setMode(BoardMode::Truncated);
  std::string message;
  EXPECT_EQ(kindOf(
                [&] {
                  rpc2.rpc({BottleValue::makeVocab("get"), BottleValue::makeVocab("axes")});
                },
                &message),
            YarpError::Kind::Malformed);
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(YarpConnection, ReadsAReversedStream) {
  PeerNameServer names;
  PeerControlBoard board(names);
  YarpConnection state(YarpNameClient(local(names.port())).query("/icub/torso/state:o"), "/eiha/test/torso/state",
                       YarpDialect::V3, 1000);
  state.reverse();
  const YarpMessage first = state.readStreamed(1000);
  const YarpMessage second = state.readStreamed(1000);
  ASSERT_TRUE(first.seq && second.seq);
  EXPECT_EQ(*second.seq, *first.seq + 1);
  const Bottle v = decodeBottle(second.payload, YarpDialect::V3, "state:o");
  ASSERT_EQ(v.size(), 3u);  // torso: 3 joints
  EXPECT_EQ(v[0].real, 0.0);
}

TEST(YarpConnection, SendsItsConnectionNameAndDataWithAnAck) {
  PeerPort port(nullptr);
  {
    YarpConnection c({"/icub/head/command:i", "127.0.0.1", port.port()}, "/eiha/77/head/command", YarpDialect::V3,
                     1000);
    c.send({BottleValue::makeVocab("ok")});  // returns only once the ack came
  }
  EXPECT_EQ(port.clientNames(), std::vector<std::string>{"/eiha/77/head/command"});
  ASSERT_EQ(port.dataReceived().size(), 1u);
  EXPECT_EQ(port.dataReceived()[0], std::string("\x09\x01\x00\x00\x01\x00\x00\x00\x6F\x6B\x00\x00", 12));
}
