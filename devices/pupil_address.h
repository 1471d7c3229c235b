#pragma once

#include <string>

#include "devices/pupil_source.h"

namespace eiha::devices {

/// Reads an eye-tracker address "pupil://HOST[:PORT][/]" into a PupilConfig
/// (host and Pupil Remote port; the rest left at their defaults, port 50020
/// when none is given). HOST is a DNS name or an IPv4 address: labels of
/// letters, digits, '_' and '-' (not first or last) separated by dots, at most 253
/// characters. Anything else (a space, a slash, '*', brackets...) would reach
/// ZeroMQ's connect and is refused here. The one parser of these addresses:
/// the command line (--eye-tracker) and the window's setup both use it.
/// Throws std::invalid_argument with a message quoting the address, e.g.
/// `bad port "99999" in "pupil://127.0.0.1:99999" (1..65535)`.
PupilConfig parsePupilAddress(const std::string& address);

}  // namespace eiha::devices
