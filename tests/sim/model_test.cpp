// MJCF loading and asset lookup: errors name the file and carry MuJoCo's own text.
#include "sim/model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/error.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("etank_model_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string load_error(const fs::path& path) {
  try {
    sim::load_model(path);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(Model, LoadsThePendulum) {
  sim::ModelPtr model = sim::load_model(sim::find_asset("pendulum.xml"));
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->nu, 1);
  EXPECT_EQ(model->nv, 1);
  EXPECT_DOUBLE_EQ(model->actuator_gear[0], 5.0);
  EXPECT_DOUBLE_EQ(model->dof_armature[0], 1.0);
  EXPECT_DOUBLE_EQ(model->dof_damping[0], 1.0);
  EXPECT_DOUBLE_EQ(model->dof_frictionloss[0], 0.01);
  EXPECT_NEAR(model->body_mass[1], 1.0, 1e-12);
  EXPECT_TRUE(model->opt.enableflags & mjENBL_ENERGY);
}

TEST(Model, MissingFileNamesThePath) {
  const std::string message = load_error("/nonexistent/dir/pendulum.xml");
  EXPECT_NE(message.find("/nonexistent/dir/pendulum.xml"), std::string::npos) << message;
}

TEST(Model, MalformedFileReportsMuJoCosErrorOnOneLine) {
  const fs::path dir = scratch_dir("malformed");
  const fs::path path = dir / "broken.xml";
  std::ofstream(path)
      << "<mujoco><worldbody><body name='a'><geom type='sphere' size='0.1'/></worldbody></mujoco>";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_GT(message.size(), path.string().size() + 25) << "MuJoCo's own text is missing: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  std::ofstream(path) << "<mujoco><worldbody><frobnicate/></worldbody></mujoco>";
  EXPECT_NE(load_error(path).find("frobnicate"), std::string::npos) << load_error(path);
  fs::remove_all(dir);
}

TEST(Model, AssetsAreFoundThroughEtankAssets) {
  const fs::path dir = scratch_dir("assets");
  fs::copy_file(sim::find_asset("pendulum.xml"), dir / "pendulum.xml");
  const char* previous = std::getenv("ETANK_ASSETS");
  const std::string saved = previous ? previous : "";
  ::setenv("ETANK_ASSETS", dir.c_str(), 1);
  EXPECT_EQ(sim::find_asset("pendulum.xml"), dir / "pendulum.xml");
  EXPECT_THROW(sim::find_asset("door/door.xml"), UserError);
  try {
    sim::find_asset("missing.xml");
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("ETANK_ASSETS"), std::string::npos) << error.what();
  }
  ::setenv("ETANK_ASSETS", saved.c_str(), 1);
  fs::remove_all(dir);
}

TEST(Model, UnknownNamesListTheKnownOnes) {
  sim::ModelPtr model = sim::load_model(sim::find_asset("pendulum.xml"));
  EXPECT_EQ(sim::require_id(*model, mjOBJ_BODY, "rod"), 1);
  try {
    sim::require_id(*model, mjOBJ_BODY, "handle");
    FAIL();
  } catch (const UserError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("handle"), std::string::npos);
    EXPECT_NE(message.find("rod"), std::string::npos);
  }
}

}  // namespace
}  // namespace etank
