#include "sim/renderer.h"

#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>

#include "sim/mujoco_support.h"
#include "sim/pixel_pass.h"

namespace rigidcal::sim {
namespace {

/// Rows [first, end) of the converted frame from the raw bottom-up buffers: the colour row copied,
/// the depth linearised, z = near / (1 - d (1 - near / far)) in double as LinearDepth computes it,
/// 0 where d = 1 (the far plane: nothing there). Branch-free: it vectorises.
RIGIDCAL_PIXEL_PASS void ConvertRows(const std::uint8_t* raw_rgb, const float* raw_depth, int width,
                                     int height, int first, int end, double near_m, double far_m,
                                     std::uint8_t* rgb, float* depth_m) {
  const size_t W = static_cast<size_t>(width), row_rgb = 3 * W;
  const double near_over_far = 1.0 - near_m / far_m;
  for (int row = first; row < end; ++row) {
    // mjr_readPixels fills rows bottom-up; OpenCV's images are top-down.
    const size_t from = static_cast<size_t>(height - 1 - row), to = static_cast<size_t>(row);
    std::copy_n(raw_rgb + from * row_rgb, row_rgb, rgb + to * row_rgb);
    const float* d = raw_depth + from * W;
    float* z = depth_m + to * W;
    for (size_t col = 0; col < W; ++col) {
      const float linear = static_cast<float>(near_m / (1.0 - d[col] * near_over_far));
      z[col] = d[col] >= 1.0f ? 0.0f : linear;
    }
  }
}

}  // namespace

Eigen::Isometry3d X_GC() {
  return Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
}

double LinearDepth(double d, double near_m, double far_m) {
  return near_m / (1.0 - d * (1.0 - near_m / far_m));
}

CameraIntrinsics MujocoCameraIntrinsics(const mjModel& model, int camera_id, int width,
                                        int height) {
  if (camera_id < 0 || camera_id >= model.ncam) {
    throw std::invalid_argument("MujocoCameraIntrinsics: no camera " + std::to_string(camera_id));
  }
  return PinholeIntrinsicsFromFovy(mj_id2name(&model, mjOBJ_CAMERA, camera_id), width, height,
                                   model.cam_fovy[camera_id]);
}

CameraIntrinsics PinholeIntrinsicsFromFovy(const std::string& camera_name, int width, int height,
                                           double fovy_deg) {
  const double fovy_rad = fovy_deg * std::numbers::pi / 180.0;
  CameraIntrinsics camera;
  camera.camera_name = camera_name;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * height / std::tan(0.5 * fovy_rad);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  camera.distortion = {0, 0, 0, 0, 0};
  return camera;
}

Eigen::Isometry3d CameraPoseInWorld(const mjModel& model, const mjData& data, int camera_id) {
  (void)model;
  return PoseFromMujocoFrame(data.cam_xpos + 3 * camera_id, data.cam_xmat + 9 * camera_id) * X_GC();
}

Renderer::Renderer(const mjModel& model, std::shared_ptr<EglContext> context, int width, int height)
    : model_(model), context_(std::move(context)), width_(width), height_(height) {
  InstallMujocoHandlers();
  if (model.vis.global.offwidth < width || model.vis.global.offheight < height) {
    std::ostringstream message;
    message << "the model's offscreen buffer is " << model.vis.global.offwidth << " x "
            << model.vis.global.offheight << ", smaller than the " << width << " x " << height
            << " requested (visual/global offwidth, offheight)";
    throw MujocoError(message.str());
  }
  context_->MakeCurrent();
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&gl_);
  mjr_defaultContext(&depth_gl_);
  mjv_makeScene(&model_, &scene_, 2000);
  if (model.vis.quality.offsamples > 0) {
    depth_model_.reset(mj_copyModel(nullptr, &model));
    if (!depth_model_) throw MujocoError("could not copy the model for the depth pass");
    depth_model_->vis.quality.offsamples = 0;
  }
  {
    // One at a time in the process: mjr_makeContext loads the OpenGL function pointers into
    // MuJoCo's globals, and simulators in several threads create their contexts at once.
    static std::mutex make_context_mutex;
    const std::lock_guard<std::mutex> lock(make_context_mutex);
    mjr_makeContext(&model_, &gl_, mjFONTSCALE_100);
    if (depth_model_) mjr_makeContext(depth_model_.get(), &depth_gl_, mjFONTSCALE_100);
  }
  for (mjrContext* gl : {&gl_, &depth_gl_}) {
    if (gl == &depth_gl_ && !depth_model_) continue;
    mjr_setBuffer(mjFB_OFFSCREEN, gl);
    if (gl->currentBuffer != mjFB_OFFSCREEN) {
      throw MujocoError("MuJoCo could not make its offscreen framebuffer current");
    }
  }
  raw_rgb_.resize(static_cast<size_t>(width) * height * 3);
  raw_depth_.resize(static_cast<size_t>(width) * height);
}

Renderer::~Renderer() {
  try {
    context_->MakeCurrent();  // mjr_freeContext frees this context's objects
  } catch (const EglError&) {
    // Nothing to free them in; the context's own destruction releases them.
  }
  mjr_freeContext(&gl_);
  if (depth_model_) mjr_freeContext(&depth_gl_);
  mjv_freeScene(&scene_);
}

void Renderer::SetDepthViewOffset(const Eigen::Isometry3d& X_CD) {
  X_CD_ = X_CD;
  depth_view_offset_ = !X_CD.isApprox(Eigen::Isometry3d::Identity(), 0.0);
}

namespace {

// Moves an OpenGL camera (pos, forward, up in W: MuJoCo's frame G looks along -z with y up) from
// the optical frame's pose X_WC to X_WC X_CD^-1.
void MoveGlCamera(const Eigen::Isometry3d& X_CD, mjvGLCamera& camera) {
  const Eigen::Vector3d pos(camera.pos[0], camera.pos[1], camera.pos[2]);
  const Eigen::Vector3d forward =
      Eigen::Vector3d(camera.forward[0], camera.forward[1], camera.forward[2]).normalized();
  Eigen::Vector3d up(camera.up[0], camera.up[1], camera.up[2]);
  up = (up - up.dot(forward) * forward).normalized();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  // C: z forward, y down, x = y cross z.
  X_WC.linear().col(2) = forward;
  X_WC.linear().col(1) = -up;
  X_WC.linear().col(0) = (-up).cross(forward);
  X_WC.translation() = pos;
  const Eigen::Isometry3d X_WV = X_WC * X_CD.inverse();
  for (int i = 0; i < 3; ++i) {
    camera.pos[i] = static_cast<float>(X_WV.translation()[i]);
    camera.forward[i] = static_cast<float>(X_WV.linear()(i, 2));
    camera.up[i] = static_cast<float>(-X_WV.linear()(i, 1));
  }
}

}  // namespace

void Renderer::RenderRaw(mjData& data, int camera_id, std::uint8_t* rgb, float* depth) {
  // This renderer's context, current in the calling thread (another simulator may have made its
  // own current here since, or this one may render from another thread than the one that made it).
  context_->MakeCurrent();
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  mjv_updateScene(&model_, &data, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  const mjrRect viewport = {0, 0, width_, height_};
  if (depth_view_offset_) {
    // The colour pass from the camera, the depth pass from the offset view.
    mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
    mjr_render(viewport, &scene_, &gl_);
    mjr_readPixels(rgb, nullptr, viewport, &gl_);
    for (mjvGLCamera& eye : scene_.camera) MoveGlCamera(X_CD_, eye);
    mjrContext& depth_gl = depth_model_ ? depth_gl_ : gl_;
    mjr_setBuffer(mjFB_OFFSCREEN, &depth_gl);
    mjr_render(viewport, &scene_, &depth_gl);
    mjr_readPixels(nullptr, depth, viewport, &depth_gl);
    return;
  }
  if (!depth_model_) {
    mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
    mjr_render(viewport, &scene_, &gl_);
    mjr_readPixels(rgb, depth, viewport, &gl_);
    return;
  }
  // The colour pass (multisampled, resolved on reading), then the depth pass of the same scene
  // (single-sampled: the depth at the pixel centres). Each context's own framebuffer is bound
  // before it renders and reads.
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  mjr_render(viewport, &scene_, &gl_);
  mjr_readPixels(rgb, nullptr, viewport, &gl_);
  mjr_setBuffer(mjFB_OFFSCREEN, &depth_gl_);
  mjr_render(viewport, &scene_, &depth_gl_);
  mjr_readPixels(nullptr, depth, viewport, &depth_gl_);
}

RenderedFrame Renderer::Render(mjData& data, int camera_id) {
  context_->MakeCurrent();
  RenderRaw(data, camera_id, raw_rgb_.data(), raw_depth_.data());
  const double extent = model_.stat.extent;
  const double near_m = model_.vis.map.znear * extent, far_m = model_.vis.map.zfar * extent;
  RenderedFrame frame;
  frame.width = width_;
  frame.height = height_;
  frame.rgb.resize(raw_rgb_.size());
  frame.depth_m.resize(raw_depth_.size());
  ConvertRows(raw_rgb_.data(), raw_depth_.data(), width_, height_, 0, height_, near_m, far_m,
              frame.rgb.data(), frame.depth_m.data());
  return frame;
}

}  // namespace rigidcal::sim
