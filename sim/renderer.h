#pragma once
// RGB-D rendering of a MuJoCo camera, converted once into OpenCV's conventions: rows top-first,
// depth linearised to metres along the optical axis (../shared/facts.md, "MuJoCo 2.2.2"), the
// camera frame G (looking along -z, y up) turned into the optical frame C (z forward, y down) by a
// rotation of pi about x, and intrinsics with square pixels and the principal point at the image
// centre. MuJoCo's rasteriser samples pixel (i, j) at its centre, so a ray through the principal
// axis lands at cx = (W - 1)/2, cy = (H - 1)/2 in OpenCV's pixel coordinates (origin at the
// top-left pixel's centre); the projection test checks this against rendered images.
//
// Colour and depth come from two passes over the same scene. The colour is multisampled (the
// model's visual/quality offsamples): its resolve averages the samples, an area integral over the
// pixel as a sensor's is. A multisampled depth buffer cannot be averaged that way: read back, it
// is one sample's depth, and Mesa's llvmpipe keeps sample 0, which lies at (-1/8, -3/8) px from
// the pixel centre (docs/benchmarks.md, "The zero-noise floor": 0.15 mm on the ring at 0.37 m).
// So the depth is rendered a second time into a single-sampled framebuffer (a second mjrContext,
// made from a copy of the model with offsamples = 0, in the same EGL context), whose rasteriser
// samples depth at the pixel centre, where the intrinsics say the pixel's ray is.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "sim/egl_context.h"

namespace rigidcal::sim {

/// X_GC: the optical frame C in MuJoCo's camera frame G (a rotation of pi about x; its own
/// inverse).
Eigen::Isometry3d X_GC();

/// Linear depth (metres along the optical axis) of a depth-buffer value d in [0, 1] for clipping
/// planes near_m, far_m: z = near / (1 - d (1 - near / far)).
double LinearDepth(double d, double near_m, double far_m);

/// The intrinsics of MuJoCo's pinhole camera with vertical field of view `fovy_deg` rendered at
/// width x height: square pixels (fx = fy = height / (2 tan(fovy / 2))), the principal point at the
/// image centre, no distortion.
CameraIntrinsics PinholeIntrinsicsFromFovy(const std::string& camera_name, int width, int height,
                                           double fovy_deg);

/// The intrinsics of camera `camera_id` rendered at width x height: fx = fy = (H/2)/tan(fovy/2),
/// cx = (W-1)/2, cy = (H-1)/2, no distortion.
CameraIntrinsics MujocoCameraIntrinsics(const mjModel& model, int camera_id, int width, int height);

/// The pose of camera `camera_id`'s optical frame in MuJoCo's world (W), after mj_forward.
Eigen::Isometry3d CameraPoseInWorld(const mjModel& model, const mjData& data, int camera_id);

/// One rendered frame, rows top-first.
struct RenderedFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< height x width x 3.
  std::vector<float> depth_m;  ///< height x width; metres along C's z; 0 where nothing (far plane).
};

/// Renders a model's cameras offscreen into an EGL context. Model apart from state: the renderer
/// holds the GPU copies of one mjModel (which must outlive it), and each call takes the state.
class Renderer {
 public:
  /// Throws MujocoError when the model's offscreen buffer (visual/global offwidth, offheight) is
  /// smaller than width x height.
  Renderer(const mjModel& model, std::shared_ptr<EglContext> context, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders camera `camera_id` in state `data` (positions computed, e.g. by mj_forward) and
  /// converts it as the header says.
  RenderedFrame Render(mjData& data, int camera_id);

  /// What Render does before converting: update the scene, render the colour pass and read its
  /// pixels, render the depth pass and read its raw depth buffer (both bottom-up) into the given
  /// buffers of width x height (x 3 for rgb). For the benchmark.
  void RenderRaw(mjData& data, int camera_id, std::uint8_t* rgb, float* depth);

  /// Renders the depth pass from the view X_WC X_CD^-1 instead of the camera's own (X_WC), so that
  /// the depth image sees every point p_C at X_CD p_C: the aligned depth of a colour-to-depth
  /// extrinsic that is off by X_CD (sim/camera_error.h). The identity (the default) leaves both
  /// passes as they were.
  void SetDepthViewOffset(const Eigen::Isometry3d& X_CD);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const mjModel& model_;
  std::shared_ptr<EglContext> context_;
  int width_, height_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext gl_;  ///< The colour pass: the model's multisampling.
  /// The depth pass: a copy of the model with offsamples = 0 and its context; null where the model
  /// itself is single-sampled (then gl_ gives both).
  std::unique_ptr<mjModel, void (*)(mjModel*)> depth_model_{nullptr, mj_deleteModel};
  mjrContext depth_gl_;
  bool depth_view_offset_ = false;
  Eigen::Isometry3d X_CD_ = Eigen::Isometry3d::Identity();
  std::vector<std::uint8_t> raw_rgb_;
  std::vector<float> raw_depth_;
};

}  // namespace rigidcal::sim
