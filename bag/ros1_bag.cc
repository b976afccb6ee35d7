#include "bag/ros1_bag.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <map>
#include <set>

namespace rigidcal::bag {
namespace {

// A quaternion (x, y, z, w: ROS's order) that is not unit is refused rather than normalised: the
// publisher is broken. 1e-6 is far above the float rounding of a serialised unit quaternion.
Eigen::Isometry3d IsometryOf(const std::string& topic, double px, double py, double pz, double qx,
                             double qy, double qz, double qw) {
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1) > 1e-6 || !std::isfinite(px + py + pz)) {
    throw BagError(topic + ": a pose with a non-unit or non-finite quaternion or position");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(px, py, pz);
  return X;
}

class Ros1Bags : public BagReader {
 public:
  explicit Ros1Bags(const std::vector<std::filesystem::path>& files) {
    for (const std::filesystem::path& file : files) {
      auto bag = std::make_unique<rosbag::Bag>();
      try {
        bag->open(file.string(), rosbag::bagmode::Read);
      } catch (const rosbag::BagException& e) {
        throw BagError(file.string() + ": not a readable ROS 1 bag (" + e.what() + ")");
      }
      files_.push_back(file.string());
      bags_.push_back(std::move(bag));
    }
  }

  Recording Read(const TopicSelection& selection) override {
    Recording recording;
    recording.files = files_;
    rosbag::View all;
    for (auto& bag : bags_) all.addQuery(*bag);
    for (const rosbag::ConnectionInfo* connection : all.getConnections()) {
      recording.topic_types[connection->topic] = connection->datatype;
    }
    enum Kind { kPose, kJoints, kImage, kInfo };
    std::map<std::string, Kind> wanted;
    for (const auto& t : selection.poses) wanted[t] = kPose;
    for (const auto& t : selection.joints) wanted[t] = kJoints;
    for (const auto& t : selection.images) wanted[t] = kImage;
    for (const auto& t : selection.camera_infos) wanted[t] = kInfo;
    std::vector<std::string> topics;
    for (const auto& [topic, kind] : wanted) {
      if (recording.topic_types.count(topic)) topics.push_back(topic);
    }
    if (topics.empty()) return recording;
    rosbag::View view;
    for (auto& bag : bags_) view.addQuery(*bag, rosbag::TopicQuery(topics));
    std::map<std::string, int> ordinals;
    try {
      for (const rosbag::MessageInstance& m : view) {
        const std::string& topic = m.getTopic();
        const std::string& type = m.getDataType();
        const double receipt_s = m.getTime().toSec();
        auto refuse_type = [&](const char* expected) {
          throw BagError(topic + ": messages of type " + type + " in the bag, expected " +
                         expected);
        };
        auto zero = [&](const ros::Time& stamp) {
          if (!stamp.isZero()) return false;
          ++recording.zero_stamps[topic];
          return true;
        };
        switch (wanted.at(topic)) {
          case kPose: {
            if (type == "geometry_msgs/PoseStamped") {
              const auto msg = m.instantiate<geometry_msgs::PoseStamped>();
              if (zero(msg->header.stamp)) break;
              const auto& p = msg->pose;
              recording.poses[topic].push_back(
                  {msg->header.stamp.toSec(), receipt_s,
                   IsometryOf(topic, p.position.x, p.position.y, p.position.z, p.orientation.x,
                              p.orientation.y, p.orientation.z, p.orientation.w)});
            } else if (type == "geometry_msgs/TransformStamped") {
              const auto msg = m.instantiate<geometry_msgs::TransformStamped>();
              if (zero(msg->header.stamp)) break;
              const auto& t = msg->transform;
              recording.poses[topic].push_back(
                  {msg->header.stamp.toSec(), receipt_s,
                   IsometryOf(topic, t.translation.x, t.translation.y, t.translation.z,
                              t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w)});
            } else {
              refuse_type("geometry_msgs/PoseStamped or TransformStamped");
            }
            break;
          }
          case kJoints: {
            if (type != "sensor_msgs/JointState") refuse_type("sensor_msgs/JointState");
            const auto msg = m.instantiate<sensor_msgs::JointState>();
            if (zero(msg->header.stamp)) break;
            StampedJoints joints{msg->header.stamp.toSec(), receipt_s,
                                 Eigen::VectorXd(msg->position.size())};
            for (size_t i = 0; i < msg->position.size(); ++i)
              joints.position[static_cast<int>(i)] = msg->position[i];
            recording.joints[topic].push_back(std::move(joints));
            break;
          }
          case kImage: {
            if (type != "sensor_msgs/Image") refuse_type("sensor_msgs/Image");
            const int ordinal = ordinals[topic]++;
            const auto msg = m.instantiate<sensor_msgs::Image>();
            if (zero(msg->header.stamp)) break;
            StampedImage image;
            image.stamp_s = msg->header.stamp.toSec();
            image.receipt_s = receipt_s;
            image.width = static_cast<int>(msg->width);
            image.height = static_cast<int>(msg->height);
            image.encoding = msg->encoding;
            image.is_bigendian = msg->is_bigendian != 0;
            image.step = msg->step;
            image.ordinal = ordinal;
            recording.images[topic].push_back(std::move(image));
            break;
          }
          case kInfo: {
            if (type != "sensor_msgs/CameraInfo") refuse_type("sensor_msgs/CameraInfo");
            const auto msg = m.instantiate<sensor_msgs::CameraInfo>();
            if (zero(msg->header.stamp)) break;
            double K[9];
            std::copy(msg->K.begin(), msg->K.end(), K);
            StampedCameraInfo info{
                msg->header.stamp.toSec(), receipt_s,
                IntrinsicsOfCameraInfo(topic, msg->header.frame_id, static_cast<int>(msg->width),
                                       static_cast<int>(msg->height), K, msg->distortion_model,
                                       msg->D)};
            std::copy(msg->R.begin(), msg->R.end(), info.R.begin());
            std::copy(msg->P.begin(), msg->P.end(), info.P.begin());
            recording.camera_infos[topic].push_back(info);
            break;
          }
        }
      }
    } catch (const rosbag::BagException& e) {
      throw BagError(files_.front() + (files_.size() > 1 ? " (and the files after it)" : "") +
                     ": reading the messages failed: " + e.what());
    } catch (const ros::Exception& e) {
      throw BagError(files_.front() + ": a message could not be decoded: " + e.what());
    }
    SortByStamp(&recording);
    return recording;
  }

  void FetchImages(const std::string& topic, const std::vector<StampedImage*>& images) override {
    std::map<int, StampedImage*> by_ordinal;
    for (StampedImage* image : images) by_ordinal[image->ordinal] = image;
    if (by_ordinal.empty()) return;
    rosbag::View view;
    for (auto& bag : bags_) view.addQuery(*bag, rosbag::TopicQuery(topic));
    int ordinal = 0;
    size_t found = 0;
    for (const rosbag::MessageInstance& m : view) {
      const auto wanted = by_ordinal.find(ordinal++);
      if (wanted == by_ordinal.end()) continue;
      const auto msg = m.instantiate<sensor_msgs::Image>();
      if (!msg)
        throw BagError(topic + ": message " + std::to_string(wanted->first) +
                       " is not a sensor_msgs/Image");
      wanted->second->data = msg->data;
      if (++found == by_ordinal.size()) return;
    }
    throw BagError(topic + ": " + std::to_string(by_ordinal.size() - found) +
                   " images not found on the second read");
  }

 private:
  std::vector<std::string> files_;
  std::vector<std::unique_ptr<rosbag::Bag>> bags_;
};

}  // namespace

std::unique_ptr<BagReader> OpenRos1Bags(const std::vector<std::filesystem::path>& files) {
  return std::make_unique<Ros1Bags>(files);
}

}  // namespace rigidcal::bag
