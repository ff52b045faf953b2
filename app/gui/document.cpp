#include "gui/document.hpp"

#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/presets.hpp>
#include <gaittrust/sweep.hpp>

namespace gaittrust::gui {

namespace {

void set_rule_value(TrustRule& rule, const std::string& key, double v) {
  if (key == "rule.kind") {
    if (v != 0 && v != 1 && v != 2) {
      throw InputError("--set", "key rule.kind",
                       "expected 0 (threshold), 1 (window) or 2 (smooth)");
    }
    rule.kind = static_cast<TrustRuleKind>(static_cast<int>(v));
  } else if (key == "rule.threshold_deg") {
    rule.threshold_deg = v;
  } else if (key == "rule.window") {
    rule.window = v;
  } else if (key == "rule.full_deg") {
    rule.full_deg = v;
  } else if (key == "rule.zero_deg") {
    rule.zero_deg = v;
  } else if (key == "rule.max_speed_deg_s") {
    rule.max_speed_deg_s = v < 0 ? std::nullopt : std::optional<double>(v);
  } else if (key == "rule.samples") {
    if (v != std::round(v)) {
      throw InputError("--set", "key rule.samples", "expected an integer");
    }
    rule.samples = static_cast<int>(v);
  } else {
    throw InputError("--set", "key " + key,
                     "expected a gait key or a rule key (rule.kind, rule.threshold_deg, ...)");
  }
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
  Snapshot next = current_;
  if (key.rfind("rule.", 0) == 0) {
    set_rule_value(next.rule, key, value);
    validate(next.rule, "--set " + key);
  } else {
    set_gait_value(next.gait, key, value, "--set");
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
  const TrustRule& r = current_.rule;
  if (key == "rule.kind") {
    return static_cast<int>(r.kind);
  }
  if (key == "rule.threshold_deg") {
    return r.threshold_deg;
  }
  if (key == "rule.window") {
    return r.window;
  }
  if (key == "rule.full_deg") {
    return r.full_deg;
  }
  if (key == "rule.zero_deg") {
    return r.zero_deg;
  }
  if (key == "rule.max_speed_deg_s") {
    return r.max_speed_deg_s.value_or(-1.0);
  }
  if (key == "rule.samples") {
    return r.samples;
  }
  return get_gait_value(current_.gait, key, "document");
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

void Document::remember_recent(const std::string& path) {
  recent_.erase(std::remove(recent_.begin(), recent_.end(), path), recent_.end());
  recent_.insert(recent_.begin(), path);
  if (recent_.size() > 10) {
    recent_.resize(10);
  }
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
