#pragma once
// Scene files (`gaittrust.scene/1`, docs/formats.md); errors name the file and key.
#include <gaittrust/sim/scene.hpp>
#include <string>
#include <string_view>

namespace gaittrust::io {

Scene parse_scene(std::string_view text, const std::string& source);
Scene read_scene_file(const std::string& path);
std::string format_scene(const Scene& scene);

}  // namespace gaittrust::io
