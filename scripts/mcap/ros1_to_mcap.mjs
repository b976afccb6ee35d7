// Rewrites a ROS 1 bag as the MCAP file `ros2 bag record -s mcap` would have written of the same
// messages, with the MCAP reference writer (@mcap/core) and ROS 2's CDR (@foxglove/cdr): profile
// ros2, one channel per topic, ros2msg schemas with their dependencies (as rosbag2 stores them),
// every message re-encoded as its ROS 2 type (ROS 1's header seq dropped, CameraInfo's D K R P
// renamed d k r p), zstd-compressed chunks. Each message keeps its header stamp; the bag's receipt
// time becomes the MCAP log time (and publish time). The bag is read by @foxglove/rosbag (lz4 chunks
// through lz4js; bz2 is refused). Only the types rigidcal imports are converted; any other topic is
// refused by name, so that nothing is dropped silently. Licences: MIT, ISC (lz4js), Apache-2.0
// (@foxglove/rosbag).
//
//   cd scripts/mcap && npm ci && node ros1_to_mcap.mjs IN.bag OUT.mcap [--chunk-size BYTES]
import { McapWriter } from "@mcap/core";
import { CdrWriter } from "@foxglove/cdr";
import * as zstd from "@foxglove/wasm-zstd";
import { Bag } from "@foxglove/rosbag";
import { FileReader } from "@foxglove/rosbag/node.js";
import lz4 from "lz4js";
import { open, rename, rm } from "node:fs/promises";

const [input, output] = process.argv.slice(2, 4);
const chunkIndex = process.argv.indexOf("--chunk-size");
const chunkSize = chunkIndex > 0 ? Number(process.argv[chunkIndex + 1]) : 1024 * 1024;
if (!input || !output || !(chunkSize > 0)) {
  console.error("usage: node ros1_to_mcap.mjs IN.bag OUT.mcap [--chunk-size BYTES]");
  process.exit(2);
}

// ROS 2 Jazzy's definitions, as rosbag2 writes a schema: the type's own, then each dependency
// after a line of '=' and "MSG: pkg/msg/Type" (comments left out).
const msg = {
  "builtin_interfaces/msg/Time": "int32 sec\nuint32 nanosec",
  "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id",
  "geometry_msgs/msg/Point": "float64 x\nfloat64 y\nfloat64 z",
  "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z",
  "geometry_msgs/msg/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1",
  "geometry_msgs/msg/Pose": "Point position\nQuaternion orientation",
  "geometry_msgs/msg/Transform": "Vector3 translation\nQuaternion rotation",
  "geometry_msgs/msg/PoseStamped": "std_msgs/Header header\nPose pose",
  "geometry_msgs/msg/TransformStamped": "std_msgs/Header header\nstring child_frame_id\nTransform transform",
  "sensor_msgs/msg/JointState":
    "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort",
  "sensor_msgs/msg/Image":
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data",
  "sensor_msgs/msg/RegionOfInterest":
    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify",
  "sensor_msgs/msg/CameraInfo":
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n" +
    "float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi",
};
const dependencies = {
  "geometry_msgs/msg/PoseStamped": ["std_msgs/msg/Header", "builtin_interfaces/msg/Time", "geometry_msgs/msg/Pose",
                                    "geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion"],
  "geometry_msgs/msg/TransformStamped": ["std_msgs/msg/Header", "builtin_interfaces/msg/Time",
                                         "geometry_msgs/msg/Transform", "geometry_msgs/msg/Vector3",
                                         "geometry_msgs/msg/Quaternion"],
  "sensor_msgs/msg/JointState": ["std_msgs/msg/Header", "builtin_interfaces/msg/Time"],
  "sensor_msgs/msg/Image": ["std_msgs/msg/Header", "builtin_interfaces/msg/Time"],
  "sensor_msgs/msg/CameraInfo": ["std_msgs/msg/Header", "builtin_interfaces/msg/Time",
                                 "sensor_msgs/msg/RegionOfInterest"],
};
function schemaText(type) {
  const parts = [msg[type]];
  for (const dependency of dependencies[type]) parts.push("=".repeat(80) + "\nMSG: " + dependency + "\n" + msg[dependency]);
  return parts.join("\n") + "\n";
}

// ROS 1 message (as @foxglove/rosmsg-serialization decodes it) to ROS 2 CDR, per type.
function header(w, h) {
  w.int32(h.stamp.sec);
  w.uint32(h.stamp.nsec);
  w.string(h.frame_id);
}
function xyz(w, v) { w.float64(v.x).float64(v.y).float64(v.z); }
function xyzw(w, q) { w.float64(q.x).float64(q.y).float64(q.z).float64(q.w); }
const encoders = {
  "geometry_msgs/PoseStamped": ["geometry_msgs/msg/PoseStamped", (w, m) => {
    header(w, m.header);
    xyz(w, m.pose.position);
    xyzw(w, m.pose.orientation);
  }],
  "geometry_msgs/TransformStamped": ["geometry_msgs/msg/TransformStamped", (w, m) => {
    header(w, m.header);
    w.string(m.child_frame_id);
    xyz(w, m.transform.translation);
    xyzw(w, m.transform.rotation);
  }],
  "sensor_msgs/JointState": ["sensor_msgs/msg/JointState", (w, m) => {
    header(w, m.header);
    w.sequenceLength(m.name.length);
    for (const name of m.name) w.string(name);
    w.float64Array(Array.from(m.position), true);
    w.float64Array(Array.from(m.velocity), true);
    w.float64Array(Array.from(m.effort), true);
  }],
  "sensor_msgs/Image": ["sensor_msgs/msg/Image", (w, m) => {
    header(w, m.header);
    w.uint32(m.height).uint32(m.width).string(m.encoding).uint8(m.is_bigendian).uint32(m.step);
    w.uint8Array(m.data, true);
  }],
  "sensor_msgs/CameraInfo": ["sensor_msgs/msg/CameraInfo", (w, m) => {
    header(w, m.header);
    w.uint32(m.height).uint32(m.width).string(m.distortion_model);
    w.float64Array(Array.from(m.D), true);
    w.float64Array(Array.from(m.K), false);
    w.float64Array(Array.from(m.R), false);
    w.float64Array(Array.from(m.P), false);
    w.uint32(m.binning_x).uint32(m.binning_y);
    w.uint32(m.roi.x_offset).uint32(m.roi.y_offset).uint32(m.roi.height).uint32(m.roi.width);
    w.uint8(m.roi.do_rectify ? 1 : 0);
  }],
};

const bag = new Bag(new FileReader(input), {
  decompress: { lz4: (buffer, size) => Uint8Array.from(lz4.decompress(buffer, size)) },
});
await bag.open();
for (const connection of bag.connections.values()) {
  if (!encoders[connection.type]) {
    console.error(`${input}: ${connection.topic} is a ${connection.type}, which this script does not convert`);
    process.exit(1);
  }
}

await zstd.isLoaded;
// Written beside the output and renamed at the end: nothing half-written at OUT on a failure.
const partial = output + ".partial";
const handle = await open(partial, "w");
try {
  let position = 0n;
  const writable = {
    position: () => position,
    write: async (buffer) => {
      await handle.write(buffer);
      position += BigInt(buffer.byteLength);
    },
  };
  const writer = new McapWriter({
    writable, useChunks: true, chunkSize,
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 1) }),
  });
  await writer.start({ profile: "ros2", library: "rigidcal scripts/mcap/ros1_to_mcap.mjs" });
  const schemas = new Map();  // ROS 2 type: schema id
  const channels = new Map();  // topic: [channel id, encoder]
  for (const connection of bag.connections.values()) {
    if (channels.has(connection.topic)) continue;  // a topic in several connections: one channel
    const [type, encoder] = encoders[connection.type];
    if (!schemas.has(type)) {
      schemas.set(type, await writer.registerSchema({
        name: type, encoding: "ros2msg", data: new TextEncoder().encode(schemaText(type)),
      }));
    }
    const channelId = await writer.registerChannel({
      schemaId: schemas.get(type), topic: connection.topic, messageEncoding: "cdr",
      metadata: new Map([["offered_qos_profiles", ""]]),
    });
    channels.set(connection.topic, [channelId, encoder]);
  }
  const counts = new Map();
  let sequence = 0;
  for await (const event of bag.messageIterator()) {
    const [channelId, encoder] = channels.get(event.topic);
    const w = new CdrWriter();
    encoder(w, event.message);
    const receiptNs = BigInt(event.timestamp.sec) * 1000000000n + BigInt(event.timestamp.nsec);
    await writer.addMessage({ channelId, sequence: sequence++, logTime: receiptNs, publishTime: receiptNs, data: w.data });
    counts.set(event.topic, (counts.get(event.topic) ?? 0) + 1);
  }
  await writer.end();
  await handle.close();
  await rename(partial, output);
  for (const [topic, count] of [...counts].sort()) console.log(`${topic}: ${count}`);
  console.log(`wrote ${output}: ${sequence} messages, ${position} bytes, zstd chunks of ${chunkSize} bytes`);
} catch (error) {
  await handle.close().catch(() => {});
  await rm(partial, { force: true });
  throw error;
}
