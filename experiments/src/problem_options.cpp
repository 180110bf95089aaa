#include "imitate/experiments/problem_options.hpp"

#include <cmath>
#include <cstdlib>

#include "imitate/core/problem_option_table.hpp"
#include "problem_options_json.hpp"

namespace imitate {

const OptionTable<ProblemSetup>& problemSetupOptionTable() {
  static const OptionTable<ProblemSetup> table = [] {
    OptionTable<ProblemSetup> t("problem");
    t.choice(
        "contact", &ProblemSetup::contact,
        std::vector<std::pair<std::string, ContactChoice>>{{"block", ContactChoice::kBlock},
                                                           {"penalty", ContactChoice::kPenalty},
                                                           {"ghost", ContactChoice::kGhost},
                                                           {"none", ContactChoice::kNone}},
        "Contact model: block (the obstacle stops the arm, as in the paper), penalty "
        "(passes through, penalised), ghost (clearance only), none");
    t.include(&ProblemSetup::options, problemOptionTable());
    return t;
  }();
  return table;
}

std::string optionFlag(const std::string& name) {
  std::string f = "--" + name;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

nlohmann::json problemOptionsJson(const ProblemSetup& setup) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : problemSetupOptionTable().specs()) {
    const std::string text = s.get(setup);
    switch (s.kind) {
      case OptionKind::kReal:
      case OptionKind::kInteger: {
        // The text reads back exactly (formatReal); JSON has no infinity, keep that as text.
        const double v = std::strtod(text.c_str(), nullptr);
        j[s.name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(text);
        break;
      }
      case OptionKind::kFlag:
        j[s.name] = text == "true";
        break;
      case OptionKind::kChoice:
        j[s.name] = text;
        break;
    }
  }
  return j;
}

void setProblemOptions(ProblemSetup& setup, const nlohmann::json& obj, const std::string& where,
                       bool require_all) {
  const auto& table = problemSetupOptionTable();
  if (!obj.is_object()) throw InputError(where + ": must be an object of problem options");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const nlohmann::json& v = *it;
    std::string text;
    if (v.is_string())
      text = v.get<std::string>();
    else if (v.is_boolean())
      text = v.get<bool>() ? "true" : "false";
    else if (v.is_number())
      text = v.dump();  // nlohmann writes doubles so that they read back exactly
    else
      text = v.dump();  // an object or array: the parser names it as a bad value
    try {
      table.set(setup, it.key(), text);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (require_all)
    for (const auto& k : table.keys())
      if (!obj.contains(k)) throw InputError(where + ": missing option '" + k + "'");
}

std::string problemOptionsProvenance(const nlohmann::json& obj) {
  if (!obj.is_object()) return obj.dump();
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  auto text = [](const nlohmann::json& v) {
    return v.is_string() ? v.get<std::string>() : v.dump();
  };
  for (const auto& s : problemSetupOptionTable().specs()) {
    if (!obj.contains(s.name)) continue;
    std::string v = text(obj[s.name]);
    if (obj[s.name].is_number()) v = option_text::formatReal(obj[s.name].get<double>());
    add(s.name + " " + v + (s.unit.empty() ? "" : " " + s.unit));
  }
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!problemSetupOptionTable().has(it.key())) add(it.key() + " " + text(*it));
  return out;
}

}  // namespace imitate
