#include "vision/ransac_plane.h"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <algorithm>
#include <mutex>

namespace rigidcal::vision {

RansacPlane FindPlaneRansac(const Eigen::Matrix3Xd& p, const RansacPlaneOptions& options) {
  RansacPlane plane;
  const Eigen::Index stride =
      options.max_points > 0
          ? std::max<Eigen::Index>(1, (p.cols() + options.max_points - 1) / options.max_points)
          : 1;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(static_cast<size_t>(p.cols() / stride + 1));
  for (Eigen::Index i = 0; i < p.cols(); i += stride) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p(0, i)), static_cast<float>(p(1, i)),
                                   static_cast<float>(p(2, i))));
  }
  if (cloud->size() < 3) return plane;
  const pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
      new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud));
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.threshold_m);
  ransac.setMaxIterations(options.max_iterations);
  ransac.setProbability(options.probability);
  bool computed = false;
  {
    // PCL's verbosity is a global: one search at a time sets and restores it (sweeps run trials in
    // several threads).
    static std::mutex verbosity_mutex;
    const std::lock_guard<std::mutex> lock(verbosity_mutex);
    const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    computed = ransac.computeModel();
    pcl::console::setVerbosityLevel(verbosity);
  }
  if (!computed) return plane;
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  if (coefficients.size() != 4) return plane;
  // a x + b y + c z + d = 0 with |(a, b, c)| = 1 (PCL's plane model).
  const Eigen::Vector3d normal = coefficients.head<3>().cast<double>();
  const double norm = normal.norm();
  if (!(norm > 0)) return plane;
  plane.normal = normal / norm;
  plane.point = -plane.normal * (static_cast<double>(coefficients[3]) / norm);
  ransac.getInliers(plane.inliers);
  plane.found = true;
  return plane;
}

}  // namespace rigidcal::vision
