#include "scenarios/synthetic_cell.h"

#include <gtest/gtest.h>

#include "calib/camera_model.h"
#include "calib/test/testing.h"

namespace rigidcal::scenarios {
namespace {

TEST(SyntheticCellTest, ExactDataTouchesTheTrueDots) {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  const dataset::Dataset data = MakeSyntheticDataset(config, 1);
  ASSERT_TRUE(data.truth.has_value());
  const Eigen::Matrix3Xd p_WD = data.board.DotsInBoard();
  for (const dataset::Touch& touch : data.touches) {
    if (touch.dot == 0 || touch.arm == "ECM") continue;
    const Eigen::Vector3d p_W = data.truth->X_WB.at(touch.arm) * touch.X_BTip.translation();
    EXPECT_TRUE(testing::CompareMatrices(p_W, p_WD.col(touch.dot - 1), 1e-12)) << touch.arm << " dot " << touch.dot;
  }
}

TEST(SyntheticCellTest, CameraSeesTheWholeBoardBeyondTheD435MinimumRange) {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  const dataset::Dataset data = MakeSyntheticDataset(config, 1);
  const Eigen::Isometry3d X_CW = data.truth->X_WC->inverse();
  for (const auto& capture : data.captures) {
    const Eigen::Isometry3d X_CM = *capture.X_CM;  // M is W
    for (int i = 0; i < data.board.dot_count(); ++i) {
      const Eigen::Vector3d p_C = X_CM * data.board.DotsInBoard().col(i);
      // facts.md: Z_min = f B / 126, about 0.25 m at 1280 x 720.
      EXPECT_GT(p_C.z(), 0.25) << "capture " << capture.id;
      const Eigen::Vector2d pixel = ProjectToPixel(*data.camera, p_C);
      EXPECT_TRUE(pixel.x() > 0 && pixel.x() < 1280 && pixel.y() > 0 && pixel.y() < 720)
          << "capture " << capture.id << " dot " << i + 1 << " at " << pixel.transpose();
    }
  }
  EXPECT_TRUE(testing::CompareTransforms(*data.captures[0].X_CM, X_CW, 1e-12, 1e-12));
}

TEST(SyntheticCellTest, SameSeedSameDataDifferentSeedDifferentData) {
  const SyntheticCellConfig config;
  const dataset::Dataset a = MakeSyntheticDataset(config, 5), b = MakeSyntheticDataset(config, 5),
                         c = MakeSyntheticDataset(config, 6);
  EXPECT_TRUE(a.touches[3].X_BTip.isApprox(b.touches[3].X_BTip, 0));
  EXPECT_FALSE(a.touches[3].X_BTip.isApprox(c.touches[3].X_BTip, 1e-12));
}

}  // namespace
}  // namespace rigidcal::scenarios
