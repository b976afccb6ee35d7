// Writes the MCAP fixtures of bag/test/mcap_test.cc with the MCAP reference writer (@mcap/core)
// and the CDR writer ROS 2 uses' (@foxglove/cdr): a short recording of the topics `rigidcal
// import` reads, as `ros2 bag record` writes them (profile ros2, CDR little-endian messages,
// chunked), once per chunk compression: none, zstd, lz4. The values follow formulas the test
// checks (message i of a topic is stamped 100 + i / 100 s). All licences MIT or ISC (lz4js).
//
//   cd scripts/mcap && npm ci && node write_fixture.mjs ../../bag/test/data
import { McapWriter } from "@mcap/core";
import { CdrWriter } from "@foxglove/cdr";
import * as zstd from "@foxglove/wasm-zstd";
import lz4 from "lz4js";
import { open } from "node:fs/promises";
import path from "node:path";

const out = process.argv[2] ?? ".";

// ROS 2 message definitions, as rosbag2 stores them (ros2msg), enough for the reader's types.
const definitions = {
  "geometry_msgs/msg/PoseStamped": "std_msgs/Header header\ngeometry_msgs/Pose pose",
  "geometry_msgs/msg/TransformStamped": "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform",
  "sensor_msgs/msg/JointState": "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort",
  "sensor_msgs/msg/Image": "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data",
  "sensor_msgs/msg/CameraInfo": "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nsensor_msgs/RegionOfInterest roi",
};

function header(w, stampNs, frameId) {
  w.int32(Number(stampNs / 1000000000n));
  w.uint32(Number(stampNs % 1000000000n));
  w.string(frameId);
}
const encode = {
  pose(stampNs, i) {
    const w = new CdrWriter();
    header(w, stampNs, "");
    w.float64(0.001 * i).float64(0.02).float64(-0.1);
    w.float64(Math.SQRT1_2).float64(0).float64(0).float64(Math.SQRT1_2);  // x y z w: 90 deg about x
    return w.data;
  },
  transform(stampNs, i) {
    const w = new CdrWriter();
    header(w, stampNs, "");
    w.string("ECM");
    w.float64(0).float64(0).float64(0.2 + 0.001 * i);
    w.float64(0).float64(0).float64(0).float64(1);
    return w.data;
  },
  joints(stampNs, i) {
    const w = new CdrWriter();
    header(w, stampNs, "");
    w.sequenceLength(3);
    for (const name of ["yaw", "pitch", "insertion"]) w.string(name);
    w.float64Array([0.1, -0.2, 0.05 + i], true);
    w.float64Array([], true);
    w.float64Array([], true);
    return w.data;
  },
  depth(stampNs, i) {
    const w = new CdrWriter();
    header(w, stampNs, "camera_color_optical_frame");
    w.uint32(1).uint32(2).string("16UC1").uint8(0).uint32(4);
    w.uint8Array([(1000 + i) & 0xff, (1000 + i) >> 8, 0, 0], true);  // 1000 + i mm, then no data
    return w.data;
  },
  info(stampNs) {
    const w = new CdrWriter();
    header(w, stampNs, "camera_color_optical_frame");
    w.uint32(720).uint32(1280).string("plumb_bob");
    w.float64Array([0, 0, 0, 0, 0], true);
    w.float64Array([920, 0, 640, 0, 920, 360, 0, 0, 1], false);
    w.float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1], false);
    w.float64Array([920, 0, 640, 0, 0, 920, 360, 0, 0, 0, 1, 0], false);
    w.uint32(0).uint32(0);
    w.uint32(0).uint32(0).uint32(0).uint32(0).uint8(0);  // roi
    return w.data;
  },
};

const topics = [
  ["/PSM1/local/measured_cp", "geometry_msgs/msg/PoseStamped", encode.pose],
  ["/ECM/local/measured_cp", "geometry_msgs/msg/TransformStamped", encode.transform],
  ["/PSM1/measured_js", "sensor_msgs/msg/JointState", encode.joints],
  ["/camera/aligned_depth_to_color/image_raw", "sensor_msgs/msg/Image", encode.depth],
  ["/camera/color/camera_info", "sensor_msgs/msg/CameraInfo", encode.info],
];

async function write(file, compression) {
  await zstd.isLoaded;
  const handle = await open(file, "w");
  let position = 0n;
  const writable = {
    position: () => position,
    write: async (buffer) => {
      await handle.write(buffer);
      position += BigInt(buffer.byteLength);
    },
  };
  const compressChunk =
    compression === "zstd" ? (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) })
    : compression === "lz4" ? (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4.compress(data)) })
    : undefined;
  // Small chunks, so that the recording spans several.
  const writer = new McapWriter({ writable, useChunks: true, chunkSize: 2048, compressChunk });
  await writer.start({ profile: "ros2", library: "rigidcal scripts/mcap/write_fixture.mjs" });
  const channels = [];
  for (const [topic, type, encoder] of topics) {
    const schemaId = await writer.registerSchema({
      name: type, encoding: "ros2msg", data: new TextEncoder().encode(definitions[type]),
    });
    const channelId = await writer.registerChannel({
      schemaId, topic, messageEncoding: "cdr", metadata: new Map([["offered_qos_profiles", ""]]),
    });
    channels.push([channelId, encoder]);
  }
  let sequence = 0;
  for (let i = 0; i < 20; ++i) {
    const stampNs = 100000000000n + BigInt(i) * 10000000n;  // 100 s + i * 10 ms
    for (const [channelId, encoder] of channels) {
      if (encoder === encode.info && i % 10 !== 0) continue;
      const data = encoder(stampNs, i);
      await writer.addMessage({ channelId, sequence: sequence++, logTime: stampNs + 1000000n, publishTime: stampNs, data });
    }
  }
  // CRTK's invalid reading: stamped 0.
  await writer.addMessage({ channelId: channels[0][0], sequence: sequence++, logTime: 101000000000n, publishTime: 0n,
                            data: encode.pose(0n, 99) });
  await writer.end();
  await handle.close();
}

for (const compression of ["none", "zstd", "lz4"]) {
  const file = path.join(out, `recording_${compression}.mcap`);
  await write(file, compression);
  console.log(`wrote ${file}`);
}
