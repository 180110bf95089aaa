// The paper's reference numbers (paper_reference.hpp), from YAML.
#include "imitate/experiments/paper_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "imitate/core/error.hpp"
#include "paper_reference_data.hpp"  // generated from specs/paper_reference.yaml

namespace imitate {

namespace {

// Reads one mapping whose every key is required and known: unknown, missing and mistyped keys
// are InputErrors naming the file, the line and the key.
class Section {
 public:
  Section(const std::string& source, const YAML::Node& parent, const std::string& name)
      : source_(source), name_(name), node_(parent[name]) {
    if (!node_) throw InputError(source_ + ": key '" + name_ + "' is missing");
    if (!node_.IsMap()) throw InputError(where(node_, name_) + " must be a mapping");
    for (const auto& kv : node_) seen_[kv.first.as<std::string>()] = false;
  }

  std::string text(const std::string& key) { return scalar(key).Scalar(); }

  double number(const std::string& key) {
    const YAML::Node n = scalar(key);
    try {
      const double v = n.as<double>();
      if (std::isfinite(v) && v >= 0) return v;
    } catch (const YAML::Exception&) {
    }
    throw InputError(where(n, key) + " must be a number >= 0, got '" + n.Scalar() + "'");
  }

  int count(const std::string& key) {
    const double v = number(key);
    if (v != std::floor(v) || v < 1 || v > 1e9)
      throw InputError(where(node_[key], key) + " must be a whole number >= 1");
    return static_cast<int>(v);
  }

  // Every key of the mapping was asked for.
  void done() const {
    for (const auto& [key, used] : seen_) {
      if (used) continue;
      std::string valid;
      for (const auto& [k, u] : seen_)
        if (u) valid += (valid.empty() ? "" : ", ") + k;
      for (const auto& kv : node_)
        if (kv.first.as<std::string>() == key)
          throw InputError(where(kv.first, key) + " is unknown; valid: " + valid);
    }
  }

 private:
  std::string where(const YAML::Node& n, const std::string& key) const {
    const auto m = n.Mark();
    std::string s = source_;
    if (m.line >= 0) s += ":" + std::to_string(m.line + 1);
    return s + ": key '" + name_ + "." + key + "'";
  }

  YAML::Node scalar(const std::string& key) {
    const YAML::Node n = node_[key];
    if (!n) throw InputError(where(node_, key) + " is missing");
    if (!n.IsScalar()) throw InputError(where(n, key) + " must be a scalar");
    seen_[key] = true;
    return n;
  }

  std::string source_, name_;
  YAML::Node node_;
  std::map<std::string, bool> seen_;
};

}  // namespace

PaperReference parsePaperReference(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(source + ": expected a mapping with conference and journal");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "conference" && key != "journal")
      throw InputError(source + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" + key +
                       "' is unknown; valid: conference, journal");
  }
  PaperReference r;
  {
    Section s(source, root, "conference");
    auto& c = r.conference;
    c.title = s.text("title");
    c.venue = s.text("venue");
    c.starts = s.count("starts");
    c.runs = s.count("runs");
    c.trial_cap = s.number("trial_cap");
    c.typical_trials_to_success = s.number("typical_trials_to_success");
    c.ds_alone_succeeds_from = s.count("ds_alone_succeeds_from");
    c.hardest_starts = s.text("hardest_starts");
    c.starts_with_a_failing_run = s.text("starts_with_a_failing_run");
    s.done();
  }
  {
    Section s(source, root, "journal");
    auto& j = r.journal;
    j.title = s.text("title");
    j.venue = s.text("venue");
    j.runs = s.count("runs");
    j.trial_cap = s.number("trial_cap");
    j.trials_to_first_success = s.number("trials_to_first_success");
    j.trials_to_convergence = s.number("trials_to_convergence");
    j.mean_trials_ds_rl = s.number("mean_trials_ds_rl");
    j.mean_trials_rl_without_ds = s.number("mean_trials_rl_without_ds");
    j.ratio_without_to_with_ds = s.number("ratio_without_to_with_ds");
    s.done();
  }
  return r;
}

PaperReference loadPaperReference(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the paper reference file");
  std::stringstream s;
  s << in.rdbuf();
  return parsePaperReference(s.str(), path);
}

const char* builtinPaperReferenceYaml() { return report::kPaperReferenceYaml; }

const PaperReference& builtinPaperReference() {
  static const PaperReference r =
      parsePaperReference(report::kPaperReferenceYaml, "built-in paper_reference.yaml");
  return r;
}

}  // namespace imitate
