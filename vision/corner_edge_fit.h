#pragma once
// Sub-pixel marker corners from the marker's whole outline: the black square's projection fitted
// to the image's intensities near its four edges, as a pixel-integrating camera records it.
//
// Why: OpenCV's cornerSubPix finds a corner where the image gradients in a window are orthogonal
// to the rays from it. On a corner that the pixel's box rounds, and in a square window that cuts a
// turned corner's two edges unequally, that condition is not met at the true corner: every
// pixel-integrating camera leaves cornerSubPix's corners about 0.12 px inside the true ones and up
// to 0.2 px along the outline, as sin(4 theta) of the marker's turn against the pixel grid
// (docs/fast-mode.md, "The rendered corner error"). The two eyes of a rectified stereo pair see a
// corner at the same turn, so this error is common to both and no stereo method averages it out.
//
// The model: the marker's outline is a convex quadrilateral Q (the four corners, projected without
// distortion, so straight edges); a pixel (u, v), the square [u - 1/2, u + 1/2] x [v - 1/2, v + 1/2]
// in OpenCV's pixel coordinates, records I = W - (W - B) area(pixel and Q), W the white around the
// marker, B its black border. The corners and the two levels are fitted by Gauss-Newton to the
// pixels within a band about the four edges: inside, the band is narrower than the black border's
// cell (no code cell is in it), outside narrower than the white margin; pixels near the corners,
// where a lens's blur rounds the corner, are left out, so the corners are where the fitted edges
// meet. A symmetric blur moves no straight edge, so the fit is unbiased under it; gamma and other
// non-linear responses, which make an edge's profile asymmetric, are not modelled.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>

namespace rigidcal::vision {

struct EdgeFitOptions {
  /// The band's half width about each edge, as a fraction of a marker cell (the side / 6: 4x4
  /// codes have 6 cells with the border) and at most max_band_px. Its inner half must stay in the
  /// border cell; its width must hold a blurred edge's whole ramp (about 2 px for a sharp lens).
  double band_cells = 0.4;
  double max_band_px = 4;
  /// Pixels whose centre is within this of a corner are left out (a lens's blur rounds corners).
  double corner_exclusion_px = 2.5;
  /// Sharp images converge (corners moving under 1e-5 px) in a few; a blurred one crawls, and
  /// is converged when its last step after these is under 1e-3 px.
  int max_iterations = 50;
};

struct EdgeFitResult {
  bool converged = false;
  std::string reason;                           ///< Why not converged; empty when it is.
  std::array<Eigen::Vector2d, 4> corners_px{};  ///< The fitted corners, in the input's order.
  double white = 0, black = 0;                  ///< The fitted levels (0-255).
  double residual_rms = 0;                      ///< RMS of the fitted pixels' residuals (levels).
  int pixels = 0;                               ///< Pixels in the band.
  int iterations = 0;
};

/// The marker outline's corners refined from `start_px` (e.g. cornerSubPix's, within about a pixel
/// of the truth) on `gray` (CV_8UC1, an undistorted image), by the header's fit. Throws
/// std::invalid_argument for an image of another type or corners that are not finite; a band that
/// leaves the image, a quadrilateral that is not convex or a fit that does not converge comes back
/// with converged = false and the reason (the corners then are `start_px`).
EdgeFitResult FitMarkerOutline(const cv::Mat& gray, const std::array<Eigen::Vector2d, 4>& start_px,
                               const EdgeFitOptions& options = {});

/// The area of the pixel square centred on (u, v) that the convex quadrilateral `quad` covers.
/// For the tests and the fit.
double PixelCoverage(const std::array<Eigen::Vector2d, 4>& quad, int u, int v);

}  // namespace rigidcal::vision
