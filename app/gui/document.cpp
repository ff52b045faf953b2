#include "gui/document.hpp"

#include <algorithm>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/model/presets.hpp>

namespace gaittrust::gui {

namespace {

// The registry's entry for `key`, gait or rule; else InputError listing every key.
const ParameterDef& parameter(const std::string& key, const std::string& source) {
  if (const ParameterDef* def = find_parameter(key)) {
    return *def;
  }
  throw InputError(source, "key " + key,
                   "expected a gait, rule or timing key: one of " +
                       parameter_key_list(gait_parameters()) + ", " +
                       parameter_key_list(rule_parameters()) + ", " +
                       parameter_key_list(timing_parameters()));
}

TrustRule default_rule() {
  TrustRule r;
  r.kind = TrustRuleKind::threshold;
  r.threshold_deg = 15.0;
  r.window = 0.01;
  r.full_deg = 10.0;
  r.zero_deg = 20.0;
  return r;
}

}  // namespace

Document::Document() {
  current_.gait = *find_preset(kDefaultPreset);
  current_.rule = default_rule();
  current_.rule.threshold_deg = 14.36;  // the spec's sidewind example
  saved_gait_ = current_.gait;
}

void Document::push_undo(const std::string& key, double now_s) {
  const bool merge = !key.empty() && key == last_key_ && now_s - last_edit_s_ < kMergeSeconds;
  if (!merge) {
    undo_.push_back(current_);
    if (undo_.size() > kMaxUndo) {
      undo_.pop_front();
    }
  }
  redo_.clear();
  last_key_ = key;
  last_edit_s_ = now_s;
}

void Document::set_value(const std::string& key, double value, double now_s) {
  const ParameterDef& def = parameter(key, "--set");
  check_parameter_value(def, value, "--set");
  Snapshot next = current_;
  if (def.owner == ParameterOwner::rule) {
    def.set(next.rule, value);
    validate(next.rule, "--set " + key);
  } else if (def.owner == ParameterOwner::timing) {
    def.set(next.timing, value);
  } else {
    def.set(next.gait, value);
    validate(next.gait, "--set " + key);
  }
  if (next == current_) {
    return;
  }
  push_undo(key, now_s);
  current_ = std::move(next);
  ++revision_;
}

double Document::value(const std::string& key) const {
  const ParameterDef& def = parameter(key, "document");
  switch (def.owner) {
    case ParameterOwner::rule:
      return def.get(current_.rule);
    case ParameterOwner::timing:
      return def.get(current_.timing);
    case ParameterOwner::gait:
      break;
  }
  return def.get(current_.gait);
}

void Document::set_gait(const Gait& gait) {
  validate(gait, "gait");
  if (gait == current_.gait) {
    return;
  }
  push_undo("", 0.0);
  current_.gait = gait;
  ++revision_;
}

void Document::set_rule(const TrustRule& rule) {
  validate(rule, "rule");
  if (rule == current_.rule) {
    return;
  }
  push_undo("", 0.0);
  current_.rule = rule;
  ++revision_;
}

void Document::set_timing(const TimingSettings& timing) {
  validate(timing, "timing");
  if (timing == current_.timing) {
    return;
  }
  push_undo("", 0.0);
  current_.timing = timing;
  ++revision_;
}

void Document::set_name(const std::string& name) {
  if (name == current_.gait.name) {
    return;
  }
  push_undo("name", 0.0);
  current_.gait.name = name;
  ++revision_;
}

bool Document::undo() {
  if (undo_.empty()) {
    return false;
  }
  redo_.push_back(current_);
  current_ = undo_.back();
  undo_.pop_back();
  last_key_.clear();
  ++revision_;
  return true;
}

bool Document::redo() {
  if (redo_.empty()) {
    return false;
  }
  undo_.push_back(current_);
  current_ = redo_.back();
  redo_.pop_back();
  last_key_.clear();
  ++revision_;
  return true;
}

namespace {

// Recent files are compared (and listed) by absolute path: "a.gait.json" opened from its folder
// and "/data/a.gait.json" are one file.
std::string absolute_path(const std::string& path) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  return ec ? path : abs.lexically_normal().string();
}

}  // namespace

void Document::remember_recent(const std::string& path) {
  const std::string abs = absolute_path(path);
  recent_.erase(std::remove(recent_.begin(), recent_.end(), abs), recent_.end());
  recent_.insert(recent_.begin(), abs);
  if (recent_.size() > kMaxRecent) {
    recent_.resize(kMaxRecent);
  }
}

void Document::set_recent_files(const std::vector<std::string>& files) {
  recent_.clear();
  for (const std::string& f : files) {
    const std::string abs = absolute_path(f);
    if (std::find(recent_.begin(), recent_.end(), abs) == recent_.end() &&
        recent_.size() < kMaxRecent) {
      recent_.push_back(abs);
    }
  }
}

void Document::discard_changes() {
  if (!dirty()) {
    return;
  }
  push_undo("", 0.0);
  current_.gait = saved_gait_;
  ++revision_;
}

void Document::open(const std::string& path) {
  Gait g = io::read_gait_file(path);
  current_.gait = std::move(g);
  saved_gait_ = current_.gait;
  undo_.clear();
  redo_.clear();
  last_key_.clear();
  path_ = path;
  remember_recent(path);
  ++revision_;
}

void Document::start_new(const Gait& gait) {
  validate(gait, "gait");
  current_.gait = gait;
  saved_gait_ = gait;
  undo_.clear();
  redo_.clear();
  last_key_.clear();
  path_.clear();
  ++revision_;
}

void Document::save_as(const std::string& path) {
  if (path.empty()) {
    throw InputError("save", "", "expected a file path");
  }
  io::write_gait_file(path, current_.gait);
  saved_gait_ = current_.gait;
  path_ = path;
  remember_recent(path);
}

}  // namespace gaittrust::gui
