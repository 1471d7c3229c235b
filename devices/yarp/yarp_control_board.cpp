#include "devices/yarp/yarp_control_board.h"

namespace eiha::devices::yarp {

namespace {

using V = BottleValue;

Bottle vocabs(std::initializer_list<const char*> words) {
  Bottle b;
  for (const char* w : words) b.push_back(V::makeVocab(w));
  return b;
}

Bottle with(Bottle b, std::initializer_list<BottleValue> more) {
  b.insert(b.end(), more.begin(), more.end());
  return b;
}

Bottle method(const char* name, std::initializer_list<BottleValue> arguments = {}) {
  return with({V::string(name)}, arguments);
}

}  // namespace

std::string controlBoardRpcPort(const std::string& robotPrefix, const std::string& part, YarpDialect dialect) {
  return robotPrefix + "/" + part + (dialect == YarpDialect::V3 ? "/rpc:i" : "/nws/rpc:i");
}

YarpControlBoard::YarpControlBoard(YarpNameClient& names, const std::string& robotPrefix, const std::string& part,
                                   const std::string& ownName, YarpDialect dialect, int timeout_ms)
    : part_(part), rpcPort_(controlBoardRpcPort(robotPrefix, part, dialect)), dialect_(dialect) {
  YarpContact contact;
  try {
    contact = names.query(rpcPort_);
  } catch (const YarpError& error) {
    if (error.kind() != YarpError::Kind::UnknownPort) throw;
    const YarpDialect other = dialect == YarpDialect::V3 ? YarpDialect::V4 : YarpDialect::V3;
    const std::string otherPort = controlBoardRpcPort(robotPrefix, part, other);
    try {
      names.query(otherPort);
    } catch (const YarpError&) {
      throw error;  // neither dialect's port: the part is simply not there
    }
    throw YarpError(YarpError::Kind::WrongDialect, rpcPort_ + " is not registered but " + otherPort +
                                                       " is: the robot runs YARP " + dialectName(other) +
                                                       ".x (use --yarp-dialect " + dialectName(other) + ")");
  }
  connection_ = std::make_unique<YarpConnection>(contact, ownName, dialect, timeout_ms);
}

void YarpControlBoard::checkStatus(const Bottle& reply, const Bottle& request) const {
  const std::string where = rpcPort_ + " answered " + bottleText(reply) + " to " + bottleText(request);
  if (reply.empty())
    throw YarpError(YarpError::Kind::Malformed, rpcPort_ + " sent an empty reply to " + bottleText(request));
  if (dialect_ == YarpDialect::V3) {
    if (reply[0].isVocab("nak")) throw YarpError(YarpError::Kind::Refused, where + " (command unknown)");
    if (reply[0].isVocab("fail")) throw YarpError(YarpError::Kind::Refused, where);
    if (!reply[0].isVocab("ok") && !(reply[0].isVocab("is") && reply.back().isVocab("ok")))
      throw YarpError(YarpError::Kind::Malformed, where);
    return;
  }
  // 4.x: the status is a vocab, or a list holding it.
  const BottleValue& status =
      reply[0].type == BottleValue::Type::List && !reply[0].list.empty() ? reply[0].list[0] : reply[0];
  if (status.isVocab("ok")) return;
  if (status.isVocab("nak") || (status.isVocab("fail") && reply.size() == 1))
    throw YarpError(YarpError::Kind::WrongDialect, where + ": a YARP 3.x answer (use --yarp-dialect 3)");
  throw YarpError(YarpError::Kind::Refused, where);
}

void YarpControlBoard::set(const Bottle& request) { checkStatus(connection_->rpc(request), request); }

BottleValue YarpControlBoard::get(const Bottle& request) {
  const Bottle reply = connection_->rpc(request);
  checkStatus(reply, request);
  // 3.x: [is] [what] value [tsta] seq t [ok]; 4.x: status value.
  const size_t at = dialect_ == YarpDialect::V3 ? 2 : 1;
  if (reply.size() <= at || (dialect_ == YarpDialect::V3 && !reply[0].isVocab("is")))
    throw YarpError(YarpError::Kind::Malformed,
                    rpcPort_ + " answered " + bottleText(reply) + " to " + bottleText(request) + ": no value");
  return reply[at];
}

int YarpControlBoard::axes() {
  const BottleValue v = dialect_ == YarpDialect::V3 ? get(vocabs({"get", "axes"})) : get(method("getAxesRPC"));
  return static_cast<int>(v.asDouble());
}

void YarpControlBoard::setRefSpeed(int joint, double speed_deg_s) {
  if (dialect_ == YarpDialect::V3)
    set(with(vocabs({"set", "vel"}), {V::int32(joint), V::float64(speed_deg_s)}));
  else
    set(method("setTrajSpeedOneRPC", {V::int32(joint), V::float64(speed_deg_s)}));
}

void YarpControlBoard::positionMove(int joint, double target_deg) {
  if (dialect_ == YarpDialect::V3)
    set(with(vocabs({"set", "pos"}), {V::int32(joint), V::float64(target_deg)}));
  else
    set(method("positionMoveOneRPC", {V::int32(joint), V::float64(target_deg)}));
}

bool YarpControlBoard::motionDone(int joint) {
  if (dialect_ == YarpDialect::V3) return get(with(vocabs({"get", "don"}), {V::int32(joint)})).asDouble() != 0.0;
  const BottleValue v = get(method("checkMotionDoneOneRPC", {V::int32(joint)}));
  return v.type == BottleValue::Type::Vocab ? v.isVocab("ok") : v.asDouble() != 0.0;
}

std::vector<double> YarpControlBoard::encoders() {
  const BottleValue v = dialect_ == YarpDialect::V3 ? get(vocabs({"get", "encs"})) : get(method("getEncoderAllRPC"));
  if (v.type != BottleValue::Type::List)
    throw YarpError(YarpError::Kind::Malformed, rpcPort_ + ": encoders are not a list (" + v.toText() + ")");
  std::vector<double> values;
  for (const BottleValue& item : v.list) values.push_back(item.asDouble());
  return values;
}

void YarpControlBoard::setPositionMode(int joint) {
  if (dialect_ != YarpDialect::V3) return;
  set({V::makeVocab("set"), V::makeVocab("icmd"), V::makeVocab("cmod"), V::int32(joint), V::makeVocab("pos")});
}

void YarpControlBoard::stopAll() {
  if (dialect_ == YarpDialect::V3) set(vocabs({"set", "stos"}));
}

}  // namespace eiha::devices::yarp
