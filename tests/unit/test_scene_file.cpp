// The scene reader's bounds: a lab-sized scene, finite coordinates, a bounded number of pipes.
#include <gtest/gtest.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/scene_file.hpp>
#include <string>

namespace {

std::string scene_error_of(const std::string& text) {
  try {
    gaittrust::io::parse_scene(text, "s.scene.json");
  } catch (const gaittrust::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, DefaultSceneRoundTrips) {
  const auto text = gaittrust::io::format_scene(gaittrust::default_scene());
  EXPECT_EQ(gaittrust::io::format_scene(gaittrust::io::parse_scene(text, "s")), text);
}

TEST(SceneFile, AstronomicalFloorIsRejectedWithItsKey) {
  const std::string msg =
      scene_error_of(R"({"format": "gaittrust.scene/1", "floor": {"x_m": [-1e308, 1e308]}})");
  EXPECT_NE(msg.find("floor.x_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("within [-100, 100] m"), std::string::npos) << msg;
}

TEST(SceneFile, FarWallAndHugePipeAreRejected) {
  EXPECT_NE(
      scene_error_of(R"({"format": "gaittrust.scene/1", "wall": {"x_m": 1e9}})").find("wall.x_m"),
      std::string::npos);
  const std::string pipe = scene_error_of(
      R"({"format": "gaittrust.scene/1", "cylinders": [{"x_m": 1, "y_m": 0, "radius_m": 1e300}]})");
  EXPECT_NE(pipe.find("cylinders[0].radius_m"), std::string::npos) << pipe;
  const std::string missing =
      scene_error_of(R"({"format": "gaittrust.scene/1", "cylinders": [{"y_m": 0}]})");
  EXPECT_NE(missing.find("cylinders[0].x_m"), std::string::npos) << missing;
}

TEST(SceneFile, TooManyPipesAreRejectedBeforeReadingThem) {
  std::string text = R"({"format": "gaittrust.scene/1", "cylinders": [)";
  for (int i = 0; i < 10001; ++i) {
    text += std::string(i ? "," : "") + R"({"x_m": 1, "y_m": 0})";
  }
  text += "]}";
  const std::string msg = scene_error_of(text);
  EXPECT_NE(msg.find("at most 10000 cylinders"), std::string::npos) << msg;
}

}  // namespace
