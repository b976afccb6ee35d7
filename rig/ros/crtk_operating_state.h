#pragma once
// crtk_msgs/operating_state, the message the dVRK publishes on `<arm>/operating_state`
// (facts.md: CRTK `operating_state`: state DISABLED/ENABLED/PAUSED/FAULT, is_homed, is_busy).
// Debian 12 does not ship crtk_msgs, so its one message is declared here by hand, with the
// definition and MD5 sum of crtk_msgs' operating_state.msg:
//   std_msgs/Header header
//   string state
//   bool is_homed
//   bool is_busy
// The MD5 sum is ROS's: md5("2176decaecbce78abc3b96ef049fabed header\nstring state\nbool
// is_homed\nbool is_busy") = b1bd4021639d9d9c5fbfff78d6ff3158 (the Header's own sum stands for
// the Header field), the same as crtk_msgs' generated code, so rigidcal interoperates with a real
// dVRK's publishers. Included only by rig/ros/*.cc (the only place that includes ROS headers).

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <std_msgs/Header.h>

#include <boost/shared_ptr.hpp>
#include <string>

namespace crtk_msgs {

struct operating_state {
  std_msgs::Header header;
  std::string state;  ///< "DISABLED", "ENABLED", "PAUSED" or "FAULT".
  bool is_homed = false;
  bool is_busy = false;

  typedef boost::shared_ptr<operating_state> Ptr;
  typedef boost::shared_ptr<operating_state const> ConstPtr;
};

}  // namespace crtk_msgs

namespace ros {
namespace message_traits {

template <>
struct IsMessage<crtk_msgs::operating_state> : TrueType {};
template <>
struct IsMessage<const crtk_msgs::operating_state> : TrueType {};
template <>
struct HasHeader<crtk_msgs::operating_state> : TrueType {};
template <>
struct HasHeader<const crtk_msgs::operating_state> : TrueType {};

template <>
struct MD5Sum<crtk_msgs::operating_state> {
  static const char* value() { return "b1bd4021639d9d9c5fbfff78d6ff3158"; }
  static const char* value(const crtk_msgs::operating_state&) { return value(); }
};

template <>
struct DataType<crtk_msgs::operating_state> {
  static const char* value() { return "crtk_msgs/operating_state"; }
  static const char* value(const crtk_msgs::operating_state&) { return value(); }
};

template <>
struct Definition<crtk_msgs::operating_state> {
  static const char* value() {
    return "std_msgs/Header header\n"
           "string state\n"
           "bool is_homed\n"
           "bool is_busy\n"
           "\n"
           "================================================================================\n"
           "MSG: std_msgs/Header\n"
           "uint32 seq\n"
           "time stamp\n"
           "string frame_id\n";
  }
  static const char* value(const crtk_msgs::operating_state&) { return value(); }
};

}  // namespace message_traits

namespace serialization {

template <>
struct Serializer<crtk_msgs::operating_state> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.header);
    stream.next(m.state);
    stream.next(m.is_homed);
    stream.next(m.is_busy);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

}  // namespace serialization
}  // namespace ros
