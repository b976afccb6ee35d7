// Writes the arm models of models/ from the DH tables: models/psm.urdf and models/ecm.urdf. The
// checked-in files are this program's output (sim/test/urdf_arm_test.cc checks that they still
// are).
//   rigidcal_write_models [MODELS_DIR]
#include <fstream>
#include <iostream>

#include "kinematics/dvrk_kinematics.h"
#include "sim/urdf_arm.h"

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : rigidcal::sim::ModelsDirectory();
  std::filesystem::create_directories(dir);
  const std::pair<const char*, rigidcal::kinematics::ArmModel> models[] = {
      {"psm.urdf", rigidcal::kinematics::NominalPsm("PSM")},
      {"ecm.urdf", rigidcal::kinematics::NominalEcm()}};
  for (const auto& [file, arm] : models) {
    std::ofstream out(dir / file);
    out << rigidcal::sim::ArmUrdf(arm);
    if (!out) {
      std::cerr << "cannot write " << (dir / file) << "\n";
      return 1;
    }
    std::cout << "wrote " << (dir / file).string() << "\n";
  }
  return 0;
}
