#include "cli_common.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "imitate/core/error.hpp"
#include "imitate/experiments/problem_options.hpp"

namespace imitate::cli {

namespace {
double toNumber(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw InputError(what + ": '" + s + "' is not a number");
  if (!std::isfinite(v)) throw InputError(what + ": '" + s + "' is not finite");
  return v;
}
}  // namespace

Eigen::VectorXd parseVector(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    v.push_back(toNumber(b == std::string::npos ? "" : item.substr(b, e - b + 1), what));
  }
  if (v.empty()) throw InputError(what + ": empty vector");
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::VectorXd parseTimeGrid(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) parts.push_back(item);
  if (parts.size() != 3) throw InputError("--times: expected a:b:n, got '" + text + "'");
  const double a = toNumber(parts[0], "--times start"), b = toNumber(parts[1], "--times end");
  const double n = toNumber(parts[2], "--times count");
  if (n < 1 || n != std::floor(n) || n > 1e7)
    throw InputError("--times: the count must be a positive integer, got '" + parts[2] + "'");
  if (n == 1) return Eigen::VectorXd::Constant(1, a);
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n), a, b);
}

Eigen::VectorXd readTimesFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open times file");
  std::vector<double> v;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::string first = line.substr(0, line.find(','));
    const auto b = first.find_first_not_of(" \t"), e = first.find_last_not_of(" \t");
    first = first.substr(b, e - b + 1);
    if (v.empty() && lineno == 1 && first == "t") continue;
    v.push_back(toNumber(first, path + ":" + std::to_string(lineno)));
  }
  if (v.empty()) throw InputError(path + ": no times");
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

CLI::Validator numberCheck(OptionKind kind, const OptionRange& range, const std::string& unit,
                           double type_lo, double type_hi) {
  const std::string what = option_text::expected(kind, range, unit, {});
  auto check = [kind, range, unit, type_lo, type_hi, what](std::string& text) -> std::string {
    const std::string given = text;
    try {
      if (kind == OptionKind::kInteger) {
        const long v = option_text::parseInteger("", text, range, unit);
        // The range holds; the flag's type must hold the value too (e.g. an int flag, 1e10).
        if (static_cast<double>(v) < type_lo || static_cast<double>(v) > type_hi)
          return "expected " + what + " that fits the flag, got '" + given + "'";
        text = std::to_string(v);
      } else {
        text = option_text::formatReal(option_text::parseReal("", text, range, unit));
      }
    } catch (const InputError&) {
      return "expected " + what + ", got '" + given + "'";
    }
    return std::string();
  };
  // The description shows in --help after the type: "INT:[1, inf)".
  return CLI::Validator(check, range.text());
}

nlohmann::json toJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

void printJson(const nlohmann::json& j) {
  // replace: a path given on the command line may hold bytes that are not UTF-8; the summary is
  // still written (with U+FFFD for them) rather than the dump throwing.
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
}

void addCommand(CLI::App& app, CLI::App* sub, std::function<void()> run) {
  (void)app;
  const std::string name = sub->get_name();
  sub->callback([name, run]() {
    try {
      run();
    } catch (const InputError& e) {
      std::cerr << "imitate " << name << ": error: " << e.what() << std::endl;
      std::exit(1);
    } catch (const std::invalid_argument& e) {
      std::cerr << "imitate " << name << ": error: " << e.what() << std::endl;
      std::exit(1);
    } catch (const std::exception& e) {
      std::cerr << "imitate " << name << ": error: " << e.what() << std::endl;
      std::exit(1);
    }
  });
}

}  // namespace imitate::cli

namespace imitate::cli {

void ProblemFlags::add(CLI::App* sub, bool allow_no_arm) {
  sub->add_option("--scene", scene,
                  "Scene YAML, or a built-in scene: paper (the default) or panda");
  sub->add_option("--model", model,
                  "Model JSON (default: learned from the default synthetic demonstrations)");
  auto* si = sub->add_option("--start-index", start_index,
                             "1-based start of the scene (1 = lowest of the paper's 23)");
  auto* sq = sub->add_option("--start", start, "Start posture q0,q1,... [rad] (use --start=...)");
  si->excludes(sq);
  sub->add_option("--goal", goal, "Goal posture [rad] (default: IK of the scene's target)");
  if (allow_no_arm)
    sub->add_flag("--no-arm", no_arm,
                  "Run the pure DS in the model's own space (needs --model, --start, --goal)");
  const auto& table = problemSetupOptionTable();
  const ProblemSetup defaults;
  option_values.assign(table.specs().size(), "");
  for (size_t i = 0; i < table.specs().size(); ++i) {
    const auto& spec = table.specs()[i];
    std::string help = spec.help;
    if (!spec.unit.empty()) help += " [" + spec.unit + "]";
    std::string type = "FLOAT";
    if (spec.kind == OptionKind::kInteger) type = "INT";
    if (spec.kind == OptionKind::kFlag) type = "BOOL";
    if (spec.kind == OptionKind::kChoice) {
      type.clear();
      for (const auto& c : spec.choices) type += (type.empty() ? "{" : ",") + c;
      type += "}";
    }
    // The table's parser checks the value (toSetup), so the message is the same everywhere.
    sub->add_option(optionFlag(spec.name), option_values[i], help)
        ->type_name(type)
        ->default_str(spec.get(defaults));
  }
}

ProblemSetup ProblemFlags::toSetup() const {
  ProblemSetup s;
  s.scene_path = scene;
  s.model_path = model;
  s.start_index = start_index;
  if (!start.empty()) s.start = parseVector(start, "--start");
  if (!goal.empty()) s.goal = parseVector(goal, "--goal");
  s.use_arm = !no_arm;
  const auto& table = problemSetupOptionTable();
  for (size_t i = 0; i < option_values.size(); ++i) {
    if (option_values[i].empty()) continue;
    const auto& spec = table.specs()[i];
    try {
      spec.set(s, option_values[i]);
    } catch (const InputError& e) {
      // "settle_time: expected ..." -> "--settle-time: expected ...": name the flag typed.
      const std::string what = e.what();
      const bool named = what.compare(0, spec.name.size() + 1, spec.name + ":") == 0;
      throw InputError(optionFlag(spec.name) +
                       (named ? what.substr(spec.name.size()) : ": " + what));
    }
  }
  std::string why;
  if (!table.validate(s, &why)) throw InputError(why);
  return s;
}

std::string ProblemFlags::option(const std::string& name) const {
  const auto* spec = problemSetupOptionTable().find(name);
  if (!spec) throw std::logic_error("ProblemFlags::option: no option " + name);
  return spec->get(toSetup());
}

nlohmann::json rolloutJson(const Rollout& r) {
  nlohmann::json j;
  j["final_distance"] = r.final_distance;
  j["success"] = r.success;
  j["steps"] = r.steps;
  j["collided"] = r.collided;
  j["min_clearance"] =
      std::isfinite(r.min_clearance) ? nlohmann::json(r.min_clearance) : nlohmann::json(nullptr);
  j["reward"] = r.reward.total;
  j["reward_parts"] = r.reward.labelled();
  return j;
}

}  // namespace imitate::cli
