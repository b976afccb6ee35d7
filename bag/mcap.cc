#include "bag/mcap.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>

namespace rigidcal::bag {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";

// Little-endian fields of an MCAP record (the specification's byte order).
class Bytes {
 public:
  Bytes(const std::uint8_t* data, size_t size, std::string where)
      : data_(data), size_(size), where_(std::move(where)) {}
  template <class T>
  T Get() {
    Need(sizeof(T));
    T value;
    std::memcpy(&value, data_ + at_, sizeof(T));  // the host is little-endian (checked at open)
    at_ += sizeof(T);
    return value;
  }
  std::string String() {
    const auto n = Get<std::uint32_t>();
    Need(n);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }
  const std::uint8_t* Take(size_t n) {
    Need(n);
    const std::uint8_t* p = data_ + at_;
    at_ += n;
    return p;
  }
  size_t left() const { return size_ - at_; }
  const std::uint8_t* here() const { return data_ + at_; }

 private:
  void Need(size_t n) const {
    if (n > size_ - at_) throw BagError(where_ + ": a record ends early (truncated or malformed)");
  }
  const std::uint8_t* data_;
  size_t size_, at_ = 0;
  std::string where_;
};

// A CDR message (the ROS 2 serialisation): a 4-byte encapsulation header, then the fields,
// each aligned to its size (at most 8) counted from after the header.
class Cdr {
 public:
  Cdr(const std::uint8_t* data, size_t size, const std::string& topic)
      : data_(data), size_(size), topic_(topic) {
    if (size < 4 || data[0] != 0 || (data[1] != 0 && data[1] != 1)) {
      throw BagError(
          topic + ": a message that is not plain CDR (encapsulation " +
          (size >= 2 ? std::to_string(data[0]) + " " + std::to_string(data[1]) : "missing") + ")");
    }
    swap_ = data[1] == 0;  // 0: CDR_BE, 1: CDR_LE (the host is little-endian)
    at_ = 4;
  }
  template <class T>
  T Get() {
    Align(sizeof(T));
    Need(sizeof(T));
    T value;
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, data_ + at_, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    std::memcpy(&value, raw, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string String() {
    const auto n = Get<std::uint32_t>();  // includes the terminating NUL
    Need(n);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n > 0 ? n - 1 : 0);
    at_ += n;
    return s;
  }
  std::vector<double> Doubles() {
    const auto n = Get<std::uint32_t>();
    if (n > size_)
      throw BagError(topic_ + ": a sequence of " + std::to_string(n) +
                     " values in a short message");
    std::vector<double> values(n);
    for (auto& v : values) v = Get<double>();
    return values;
  }
  std::vector<std::uint8_t> Octets() {
    const auto n = Get<std::uint32_t>();
    Need(n);
    std::vector<std::uint8_t> bytes(data_ + at_, data_ + at_ + n);
    at_ += n;
    return bytes;
  }
  void SkipOctets() { at_ += Take(Get<std::uint32_t>()); }
  double Stamp() {  // builtin_interfaces/Time
    const auto sec = Get<std::int32_t>();
    const auto nanosec = Get<std::uint32_t>();
    return sec + nanosec * 1e-9;
  }

 private:
  size_t Take(size_t n) {
    Need(n);
    return n;
  }
  void Align(size_t n) { at_ = 4 + (at_ - 4 + n - 1) / n * n; }
  void Need(size_t n) const {
    if (at_ > size_ || n > size_ - at_)
      throw BagError(topic_ + ": a message ends early (malformed CDR)");
  }
  const std::uint8_t* data_;
  size_t size_, at_ = 0;
  bool swap_ = false;
  std::string topic_;
};

Eigen::Isometry3d Isometry(const std::string& topic, const double (&p)[3], const double (&q)[4]) {
  const Eigen::Quaterniond quaternion(q[3], q[0], q[1], q[2]);
  if (!std::isfinite(quaternion.norm()) || std::abs(quaternion.norm() - 1) > 1e-6 ||
      !std::isfinite(p[0] + p[1] + p[2])) {
    throw BagError(topic + ": a pose with a non-unit or non-finite quaternion or position");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quaternion.toRotationMatrix();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

struct Channel {
  std::string topic, type, encoding;
};

// One pass over the files' messages: `on_message(channel, log_time_s, data, size)`.
class McapFiles : public BagReader {
 public:
  explicit McapFiles(const std::vector<std::filesystem::path>& files) {
    const std::uint16_t one = 1;
    std::uint8_t first;
    std::memcpy(&first, &one, 1);
    if (first != 1) throw BagError("the MCAP reader needs a little-endian host");
    for (const auto& file : files) files_.push_back(file.string());
  }

  Recording Read(const TopicSelection& selection) override {
    Recording recording;
    recording.files = files_;
    enum Kind { kPose, kJoints, kImage, kInfo };
    std::map<std::string, Kind> wanted;
    for (const auto& t : selection.poses) wanted[t] = kPose;
    for (const auto& t : selection.joints) wanted[t] = kJoints;
    for (const auto& t : selection.images) wanted[t] = kImage;
    for (const auto& t : selection.camera_infos) wanted[t] = kInfo;
    std::map<std::string, int> ordinals;
    ForEachMessage([&](const Channel& channel, double receipt_s, const std::uint8_t* data,
                       size_t size) {
      recording.topic_types[channel.topic] = channel.type;
      const auto kind = wanted.find(channel.topic);
      if (kind == wanted.end()) return;
      const std::string& topic = channel.topic;
      const std::string& type = channel.type;
      auto refuse_type = [&](const char* expected) {
        throw BagError(topic + ": messages of type " + type + " in the bag, expected " + expected);
      };
      if (channel.encoding != "cdr")
        throw BagError(topic + ": message encoding '" + channel.encoding + "', expected cdr");
      const int ordinal = kind->second == kImage ? ordinals[topic]++ : 0;
      Cdr cdr(data, size, topic);
      const double stamp_s = cdr.Stamp();
      const std::string frame_id = cdr.String();
      if (stamp_s == 0) {
        ++recording.zero_stamps[topic];
        return;
      }
      switch (kind->second) {
        case kPose: {
          double p[3], q[4];
          if (type == "geometry_msgs/msg/PoseStamped") {
          } else if (type == "geometry_msgs/msg/TransformStamped") {
            cdr.String();  // child_frame_id
          } else {
            refuse_type("geometry_msgs/msg/PoseStamped or TransformStamped");
          }
          for (double& v : p) v = cdr.Get<double>();
          for (double& v : q) v = cdr.Get<double>();
          recording.poses[topic].push_back({stamp_s, receipt_s, Isometry(topic, p, q)});
          break;
        }
        case kJoints: {
          if (type != "sensor_msgs/msg/JointState") refuse_type("sensor_msgs/msg/JointState");
          const auto names = cdr.Get<std::uint32_t>();
          for (std::uint32_t i = 0; i < names; ++i) cdr.String();
          const std::vector<double> position = cdr.Doubles();
          recording.joints[topic].push_back(
              {stamp_s, receipt_s,
               Eigen::Map<const Eigen::VectorXd>(position.data(),
                                                 static_cast<int>(position.size()))});
          break;
        }
        case kImage: {
          if (type != "sensor_msgs/msg/Image") refuse_type("sensor_msgs/msg/Image");
          StampedImage image;
          image.stamp_s = stamp_s;
          image.receipt_s = receipt_s;
          image.height = static_cast<int>(cdr.Get<std::uint32_t>());
          image.width = static_cast<int>(cdr.Get<std::uint32_t>());
          image.encoding = cdr.String();
          image.is_bigendian = cdr.Get<std::uint8_t>() != 0;
          image.step = cdr.Get<std::uint32_t>();
          image.ordinal = ordinal;
          recording.images[topic].push_back(std::move(image));
          break;
        }
        case kInfo: {
          if (type != "sensor_msgs/msg/CameraInfo") refuse_type("sensor_msgs/msg/CameraInfo");
          const auto height = static_cast<int>(cdr.Get<std::uint32_t>());
          const auto width = static_cast<int>(cdr.Get<std::uint32_t>());
          const std::string model = cdr.String();
          const std::vector<double> D = cdr.Doubles();
          double K[9];
          for (double& k : K) k = cdr.Get<double>();
          StampedCameraInfo info{
              stamp_s, receipt_s,
              IntrinsicsOfCameraInfo(topic, frame_id, width, height, K, model, D)};
          for (double& r : info.R) r = cdr.Get<double>();
          for (double& p : info.P) p = cdr.Get<double>();
          recording.camera_infos[topic].push_back(info);
          break;
        }
      }
    });
    SortByStamp(&recording);
    return recording;
  }

  void FetchImages(const std::string& topic, const std::vector<StampedImage*>& images) override {
    std::map<int, StampedImage*> by_ordinal;
    for (StampedImage* image : images) by_ordinal[image->ordinal] = image;
    if (by_ordinal.empty()) return;
    int ordinal = 0;
    size_t found = 0;
    ForEachMessage([&](const Channel& channel, double, const std::uint8_t* data, size_t size) {
      if (channel.topic != topic) return;
      const auto wanted = by_ordinal.find(ordinal++);
      if (wanted == by_ordinal.end()) return;
      Cdr cdr(data, size, topic);
      cdr.Stamp();
      cdr.String();
      cdr.Get<std::uint32_t>();
      cdr.Get<std::uint32_t>();
      cdr.String();
      cdr.Get<std::uint8_t>();
      cdr.Get<std::uint32_t>();
      wanted->second->data = cdr.Octets();
      ++found;
    });
    if (found != by_ordinal.size()) {
      throw BagError(topic + ": " + std::to_string(by_ordinal.size() - found) +
                     " images not found on the second read");
    }
  }

 private:
  using OnMessage = std::function<void(const Channel&, double, const std::uint8_t*, size_t)>;

  void ForEachMessage(const OnMessage& on_message) {
    for (const std::string& file : files_) {
      std::ifstream in(file, std::ios::binary);
      if (!in) throw BagError(file + ": cannot be opened");
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                            std::istreambuf_iterator<char>());
      if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw BagError(file + ": not an MCAP file");
      std::map<std::uint16_t, std::pair<std::string, std::string>> schemas;  // id: name, encoding
      std::map<std::uint16_t, Channel> channels;
      Records(file, bytes.data() + 8, bytes.size() - 8, schemas, channels, on_message,
              /*in_chunk=*/false);
    }
  }

  // The records of `data` (a file after its magic, or a chunk's records).
  void Records(const std::string& file, const std::uint8_t* data, size_t size,
               std::map<std::uint16_t, std::pair<std::string, std::string>>& schemas,
               std::map<std::uint16_t, Channel>& channels, const OnMessage& on_message,
               bool in_chunk) {
    Bytes records(data, size, file);
    while (records.left() > 0) {
      if (!in_chunk && records.left() == 8 && std::memcmp(records.here(), kMagic, 8) == 0)
        return;  // the end magic
      const auto opcode = records.Get<std::uint8_t>();
      const auto length = records.Get<std::uint64_t>();
      if (length > records.left()) {
        throw BagError(file + ": a record of " + std::to_string(length) +
                       " bytes runs past the end (truncated?)");
      }
      Bytes record(records.Take(length), length, file);
      switch (opcode) {
        case 0x02:  // Footer: the data ends
          if (!in_chunk) return;
          break;
        case 0x03: {  // Schema
          const auto id = record.Get<std::uint16_t>();
          std::string name = record.String();
          std::string encoding = record.String();
          schemas[id] = {std::move(name), std::move(encoding)};
          break;
        }
        case 0x04: {  // Channel
          const auto id = record.Get<std::uint16_t>();
          const auto schema_id = record.Get<std::uint16_t>();
          Channel channel;
          channel.topic = record.String();
          channel.encoding = record.String();
          const auto schema = schemas.find(schema_id);
          channel.type = schema == schemas.end() ? "(no schema)" : schema->second.first;
          channels[id] = std::move(channel);
          break;
        }
        case 0x05: {  // Message
          const auto channel_id = record.Get<std::uint16_t>();
          record.Get<std::uint32_t>();  // sequence
          const auto log_time_ns = record.Get<std::uint64_t>();
          record.Get<std::uint64_t>();  // publish_time
          const auto channel = channels.find(channel_id);
          if (channel == channels.end()) {
            throw BagError(file + ": a message on channel " + std::to_string(channel_id) +
                           ", which no Channel record defines");
          }
          on_message(channel->second, static_cast<double>(log_time_ns) * 1e-9, record.here(),
                     record.left());
          break;
        }
        case 0x06: {                    // Chunk
          record.Get<std::uint64_t>();  // message_start_time
          record.Get<std::uint64_t>();  // message_end_time
          const auto uncompressed_size = record.Get<std::uint64_t>();
          record.Get<std::uint32_t>();  // uncompressed_crc
          const std::string compression = record.String();
          const auto compressed_size = record.Get<std::uint64_t>();
          const std::uint8_t* compressed = record.Take(compressed_size);
          const std::vector<std::uint8_t> chunk =
              Decompress(file, compression, compressed, compressed_size, uncompressed_size);
          Records(file, chunk.data(), chunk.size(), schemas, channels, on_message,
                  /*in_chunk=*/true);
          break;
        }
        default:  // header, indexes, attachments, metadata, statistics, summary offsets, data end
          break;
      }
    }
  }

  static std::vector<std::uint8_t> Decompress(const std::string& file,
                                              const std::string& compression,
                                              const std::uint8_t* data, size_t size,
                                              std::uint64_t uncompressed_size) {
    if (uncompressed_size > (std::uint64_t{1} << 34))
      throw BagError(file + ": a chunk claims " + std::to_string(uncompressed_size) + " bytes");
    // Checked before the buffer is allocated (a corrupt size would allocate and clear gigabytes):
    // an uncompressed chunk is its own size; no codec expands beyond its largest ratio (lz4 about
    // 255 : 1; zstd's RLE blocks 128 KiB from 4 bytes, 32768 : 1), plus a block of slack.
    if (compression.empty() && size != uncompressed_size)
      throw BagError(file + ": an uncompressed chunk's sizes differ");
    const std::uint64_t max_ratio = compression == "lz4" ? 256 : 32768;
    if (uncompressed_size > max_ratio * size + (std::uint64_t{1} << 17))
      throw BagError(file + ": a " + compression + " chunk of " + std::to_string(size) +
                     " bytes claims " + std::to_string(uncompressed_size) +
                     " bytes uncompressed, more than the codec can expand to");
    std::vector<std::uint8_t> out(uncompressed_size);
    if (compression.empty()) {
      // An empty chunk: out.data() may be null, which memcpy must not be given even for 0 bytes.
      if (size > 0) std::memcpy(out.data(), data, size);
    } else if (compression == "zstd") {
      const size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
      if (ZSTD_isError(n) || n != uncompressed_size) {
        throw BagError(file + ": a zstd chunk does not decompress" +
                       (ZSTD_isError(n) ? std::string(": ") + ZSTD_getErrorName(n) : ""));
      }
    } else if (compression == "lz4") {
      LZ4F_dctx* context = nullptr;
      if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION)))
        throw BagError("lz4: no context");
      size_t in_at = 0, out_at = 0, status = 1;
      while (status != 0 && in_at < size && out_at < out.size()) {
        size_t in_n = size - in_at, out_n = out.size() - out_at;
        status =
            LZ4F_decompress(context, out.data() + out_at, &out_n, data + in_at, &in_n, nullptr);
        if (LZ4F_isError(status)) {
          LZ4F_freeDecompressionContext(context);
          throw BagError(file + ": an lz4 chunk does not decompress: " + LZ4F_getErrorName(status));
        }
        in_at += in_n;
        out_at += out_n;
      }
      LZ4F_freeDecompressionContext(context);
      if (out_at != uncompressed_size)
        throw BagError(file + ": an lz4 chunk decompresses to the wrong size");
    } else {
      throw BagError(file + ": chunk compression '" + compression +
                     "': rigidcal reads none, zstd and lz4");
    }
    return out;
  }

  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<BagReader> OpenMcapFiles(const std::vector<std::filesystem::path>& files) {
  return std::make_unique<McapFiles>(files);
}

}  // namespace rigidcal::bag
