#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/scene_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <limits>

#include "text/json_reader.hpp"

namespace gaittrust::io {

namespace {

using detail::ObjectReader;

// A lab, not a planet: every coordinate and size within 100 m (the robot moves centimetres a
// second, and the renderer's textures and the map error's distance queries scale with them), and
// at most 10 000 pipes.
constexpr double kMaxSceneExtentM = 100.0;
constexpr std::size_t kMaxCylinders = 10000;

double coordinate(ObjectReader& r, const std::string& key, double v) {
  if (!(std::abs(v) <= kMaxSceneExtentM)) {
    r.fail(key, "expected a coordinate within [-100, 100] m");
  }
  return v;
}

std::array<unsigned char, 3> color_of(ObjectReader& r, const std::string& key,
                                      std::array<unsigned char, 3> fallback) {
  if (!r.has(key)) {
    return fallback;
  }
  const auto& v = r.get(key);
  if (!v.is_array() || v.size() != 3) {
    r.fail(key, "expected [R, G, B] with 0..255");
  }
  std::array<unsigned char, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number_integer() || v[i].get<long long>() < 0 || v[i].get<long long>() > 255) {
      r.fail(key, "expected [R, G, B] with 0..255");
    }
    out[i] = static_cast<unsigned char>(v[i].get<int>());
  }
  return out;
}

std::pair<double, double> range_of(ObjectReader& r, const std::string& key,
                                   std::pair<double, double> fallback) {
  if (!r.has(key)) {
    return fallback;
  }
  const auto& v = r.get(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      !(v[0].get<double>() < v[1].get<double>()) || !std::isfinite(v[0].get<double>()) ||
      !std::isfinite(v[1].get<double>())) {
    r.fail(key, "expected [min, max] with min < max");
  }
  if (std::abs(v[0].get<double>()) > kMaxSceneExtentM ||
      std::abs(v[1].get<double>()) > kMaxSceneExtentM) {
    r.fail(key, "expected [min, max] within [-100, 100] m");
  }
  return {v[0].get<double>(), v[1].get<double>()};
}

double positive(ObjectReader& r, const std::string& key, double fallback) {
  const double v = r.number_or(key, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) {
    r.fail(key, "expected a positive number");
  }
  return v;
}

double size_m(ObjectReader& r, const std::string& key, double fallback) {
  const double v = positive(r, key, fallback);
  if (v > kMaxSceneExtentM) {
    r.fail(key, "expected a size of at most 100 m");
  }
  return v;
}

SceneTexture texture_of(ObjectReader& r, SceneTexture t) {
  const long long seed = r.integer_or("texture_seed", t.seed);
  if (seed < 0 || seed > 0xffffffffLL) {
    r.fail("texture_seed", "expected 0..4294967295");
  }
  t.seed = static_cast<unsigned>(seed);
  t.pixels_per_m = positive(r, "texture_pixels_per_m", t.pixels_per_m);
  if (t.pixels_per_m > 2000) {
    r.fail("texture_pixels_per_m", "expected at most 2000");
  }
  t.base = color_of(r, "color", t.base);
  return t;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source) {
  const nlohmann::json doc = detail::parse_json(text, source);
  ObjectReader root(doc, source, "");
  if (root.string("format") != "gaittrust.scene/1") {
    root.fail("format", "expected \"gaittrust.scene/1\"");
  }
  Scene s;
  s.name = root.string_or("name", "scene");
  if (root.has("floor")) {
    ObjectReader f = root.object("floor");
    std::tie(s.floor_x_min_m, s.floor_x_max_m) =
        range_of(f, "x_m", {s.floor_x_min_m, s.floor_x_max_m});
    std::tie(s.floor_y_min_m, s.floor_y_max_m) =
        range_of(f, "y_m", {s.floor_y_min_m, s.floor_y_max_m});
    s.floor_texture = texture_of(f, s.floor_texture);
    f.finish(nullptr);
  }
  if (root.has("wall")) {
    ObjectReader w = root.object("wall");
    s.wall_x_m = coordinate(w, "x_m", w.number_or("x_m", s.wall_x_m));
    std::tie(s.wall_y_min_m, s.wall_y_max_m) = range_of(w, "y_m", {s.wall_y_min_m, s.wall_y_max_m});
    s.wall_height_m = size_m(w, "height_m", s.wall_height_m);
    s.wall_texture = texture_of(w, s.wall_texture);
    w.finish(nullptr);
  }
  if (root.has("cylinders")) {
    const auto& list = root.get("cylinders");
    if (!list.is_array()) {
      root.fail("cylinders", "expected an array of cylinders");
    }
    if (list.size() > kMaxCylinders) {
      root.fail("cylinders",
                "expected at most 10000 cylinders, got " + std::to_string(list.size()));
    }
    s.cylinders.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      ObjectReader c(list[i], source, "cylinders[" + std::to_string(i) + "]");
      SceneCylinder cyl;
      cyl.x_m = coordinate(c, "x_m", c.number("x_m"));
      cyl.y_m = coordinate(c, "y_m", c.number("y_m"));
      cyl.radius_m = size_m(c, "radius_m", cyl.radius_m);
      cyl.height_m = size_m(c, "height_m", cyl.height_m);
      cyl.color = color_of(c, "color", cyl.color);
      c.finish(nullptr);
      s.cylinders.push_back(cyl);
    }
  }
  root.finish(nullptr);
  return s;
}

Scene read_scene_file(const std::string& path) {
  return parse_scene(read_text_file(path, kSmallDocumentMaxBytes), path);
}

std::string format_scene(const Scene& s) {
  using J = nlohmann::ordered_json;
  auto color = [](const std::array<unsigned char, 3>& c) { return J::array({c[0], c[1], c[2]}); };
  auto texture = [&](J& j, const SceneTexture& t) {
    j["texture_seed"] = t.seed;
    j["texture_pixels_per_m"] = t.pixels_per_m;
    j["color"] = color(t.base);
  };
  J doc;
  doc["format"] = "gaittrust.scene/1";
  doc["name"] = s.name;
  J floor{{"x_m", {s.floor_x_min_m, s.floor_x_max_m}}, {"y_m", {s.floor_y_min_m, s.floor_y_max_m}}};
  texture(floor, s.floor_texture);
  doc["floor"] = floor;
  J wall{{"x_m", s.wall_x_m},
         {"y_m", {s.wall_y_min_m, s.wall_y_max_m}},
         {"height_m", s.wall_height_m}};
  texture(wall, s.wall_texture);
  doc["wall"] = wall;
  doc["cylinders"] = J::array();
  for (const auto& c : s.cylinders) {
    doc["cylinders"].push_back(J{{"x_m", c.x_m},
                                 {"y_m", c.y_m},
                                 {"radius_m", c.radius_m},
                                 {"height_m", c.height_m},
                                 {"color", color(c.color)}});
  }
  return doc.dump(2) + "\n";
}

}  // namespace gaittrust::io
