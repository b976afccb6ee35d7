#include "sim/mjcf.h"

#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/mujoco_support.h"
#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim {
namespace {

class MjcfTest : public testing::MujocoTest {};

TEST_F(MjcfTest, TheMarkerTextureIsTheBoardsMarker) {
  const Board board;
  const std::vector<std::uint8_t> png = MarkerTexturePng(board);
  cv::Mat image = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 600);  // 6 cells of 100 px for DICT_4X4
  cv::Mat padded;              // detection needs the white quiet zone the board gives it
  cv::copyMakeBorder(image, padded, 100, 100, 100, 100, cv::BORDER_CONSTANT, cv::Scalar(255));
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(padded, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                           corners, ids);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], board.marker_id);
  EXPECT_THROW(ArucoDictionaryId("DICT_9X9_1"), std::invalid_argument);
}

TEST_F(MjcfTest, TheGeneratedCellCompilesWithItsNamedParts) {
  const SimulationConfig config = DefaultSimulationConfig();
  CellTruthGeometry geometry;
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    const kinematics::ArmModel model =
        arm == "ECM" ? kinematics::NominalEcm() : kinematics::NominalPsm(arm);
    geometry.arms[arm] = ParseArmUrdf(ArmUrdf(model));
    geometry.X_WB[arm] = DesignedBasePose(config.cell.arms.at(arm));
  }
  geometry.X_KA = config.cell.X_KA;
  const std::string xml = CellMjcf(config.cell, config.camera, geometry);
  const ModelPtr model =
      LoadModelFromXml(xml, {{kMarkerTextureFile, MarkerTexturePng(config.cell.board)},
                             {kCharucoTextureFile, CharucoTexturePng(config.cell.charuco)}});
  EXPECT_EQ(model->nq, 6 + 6 + 4);
  // The ChArUco target: a mocap body, the print on a plate that spans the chessboard and
  // half a square of margin all round (200 + 25 by 150 + 25 mm).
  const int charuco = mj_name2id(model.get(), mjOBJ_BODY, kCharucoBody);
  ASSERT_GE(charuco, 0);
  EXPECT_GE(model->body_mocapid[charuco], 0);
  const int plate = mj_name2id(model.get(), mjOBJ_GEOM, "charuco");
  ASSERT_GE(plate, 0);
  EXPECT_NEAR(model->geom_size[3 * plate], 0.1125, 1e-12);
  EXPECT_NEAR(model->geom_size[3 * plate + 1], 0.0875, 1e-12);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_CAMERA, kCameraName), 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_SITE, "ECM/adapter_tip"), 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "PSM1/marker"), 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_JOINT, "PSM2/outer_insertion_joint"), 0);
  EXPECT_EQ(model->vis.global.offwidth, 1280);
  // Pinned for the depth linearisation.
  EXPECT_DOUBLE_EQ(model->stat.extent, 1.0);
  EXPECT_FLOAT_EQ(model->vis.map.znear, static_cast<float>(kNearClip_m));
}

}  // namespace
}  // namespace rigidcal::sim
