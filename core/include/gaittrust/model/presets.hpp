#pragma once
// The shipped gaits. The same gaits are in assets/gaits/*.gait.json (a test keeps them equal), so
// the command line needs no data directory at run time.
#include <gaittrust/model/gait.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace gaittrust {

const std::vector<Gait>& presets();
std::optional<Gait> find_preset(std::string_view name);
inline constexpr std::string_view kDefaultPreset = "sidewind";

}  // namespace gaittrust
