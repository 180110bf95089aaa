#include "imitate/core/velocity_model.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/core/error.hpp"

namespace imitate {

using nlohmann::json;

VelocityModel learnVelocityModel(const DemoSet& demos, const GmmFitOptions& fit,
                                 const AlignmentOptions& align, GmmFitReport* report) {
  VelocityModel m;
  const Eigen::MatrixXd data = velocityTrainingData(demos, align, &m.duration);
  m.gmm = Gmm::fit(data, fit, report);
  m.names = demos.names;
  return m;
}

std::string velocityModelToJson(const VelocityModel& model) {
  json j;
  j["duration"] = model.duration;
  j["input_dim"] = 1;
  j["output_dim"] = model.outputDim();
  j["names"] = model.names;
  json comps = json::array();
  for (const auto& c : model.gmm.components()) {
    json jc;
    jc["prior"] = c.prior;
    jc["mean"] = std::vector<double>(c.mean.data(), c.mean.data() + c.mean.size());
    json cov = json::array();
    for (int r = 0; r < c.covariance.rows(); ++r) {
      std::vector<double> row(c.covariance.cols());
      for (int q = 0; q < c.covariance.cols(); ++q) row[q] = c.covariance(r, q);
      cov.push_back(row);
    }
    jc["covariance"] = cov;
    comps.push_back(jc);
  }
  j["components"] = comps;
  return j.dump(2);
}

void saveVelocityModel(const VelocityModel& model, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out << velocityModelToJson(model) << '\n';
  if (!out) throw InputError(path + ": write failed");
}

namespace {
double number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + " is not finite");
  return v;
}
const json& field(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) throw InputError(where + " must be an object");
  auto it = obj.find(key);
  if (it == obj.end()) throw InputError(where + ": missing field '" + key + "'");
  return *it;
}
}  // namespace

VelocityModel velocityModelFromJson(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    throw InputError(source + ": malformed JSON: " + e.what());
  }
  VelocityModel m;
  m.duration = number(field(j, "duration", source), source + ": field 'duration'");
  if (!(m.duration > 0)) throw InputError(source + ": field 'duration' must be > 0");
  const double in_dim = number(field(j, "input_dim", source), source + ": field 'input_dim'");
  if (in_dim != 1) throw InputError(source + ": field 'input_dim' must be 1 (time)");
  const double out_d = number(field(j, "output_dim", source), source + ": field 'output_dim'");
  if (out_d < 1 || out_d != std::floor(out_d) || out_d > 1000)
    throw InputError(source + ": field 'output_dim' must be a positive integer");
  const int n = static_cast<int>(out_d), d = n + 1;
  const json& comps = field(j, "components", source);
  if (!comps.is_array() || comps.empty())
    throw InputError(source + ": field 'components' must be a non-empty array");
  std::vector<Gmm::Component> cs;
  for (size_t k = 0; k < comps.size(); ++k) {
    const std::string w = source + ": components[" + std::to_string(k) + "]";
    Gmm::Component c;
    c.prior = number(field(comps[k], "prior", w), w + ".prior");
    if (!(c.prior > 0)) throw InputError(w + ".prior must be > 0");
    const json& mean = field(comps[k], "mean", w);
    if (!mean.is_array() || static_cast<int>(mean.size()) != d)
      throw InputError(w + ".mean must be an array of " + std::to_string(d) + " numbers");
    c.mean.resize(d);
    for (int i = 0; i < d; ++i) c.mean[i] = number(mean[i], w + ".mean[" + std::to_string(i) + "]");
    const json& cov = field(comps[k], "covariance", w);
    if (!cov.is_array() || static_cast<int>(cov.size()) != d)
      throw InputError(w + ".covariance must be " + std::to_string(d) + " x " + std::to_string(d));
    c.covariance.resize(d, d);
    for (int r = 0; r < d; ++r) {
      if (!cov[r].is_array() || static_cast<int>(cov[r].size()) != d)
        throw InputError(w + ".covariance[" + std::to_string(r) + "] must have " +
                         std::to_string(d) + " numbers");
      for (int q = 0; q < d; ++q)
        c.covariance(r, q) = number(
            cov[r][q], w + ".covariance[" + std::to_string(r) + "][" + std::to_string(q) + "]");
    }
    cs.push_back(std::move(c));
  }
  double total = 0;
  for (const auto& c : cs) total += c.prior;
  if (std::abs(total - 1.0) > 1e-6)
    throw InputError(source + ": field 'components': priors sum to " + std::to_string(total) +
                     ", not 1");
  try {
    m.gmm = Gmm(std::move(cs));
  } catch (const std::invalid_argument& e) {
    throw InputError(source + ": " + e.what());
  }
  if (j.contains("names")) {
    const json& names = j["names"];
    if (!names.is_array() || static_cast<int>(names.size()) != n)
      throw InputError(source + ": field 'names' must list " + std::to_string(n) + " strings");
    for (const auto& s : names) {
      if (!s.is_string()) throw InputError(source + ": field 'names' must hold strings");
      m.names.push_back(s.get<std::string>());
    }
  } else {
    for (int i = 0; i < n; ++i) m.names.push_back("q" + std::to_string(i));
  }
  return m;
}

VelocityModel loadVelocityModel(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  return velocityModelFromJson(ss.str(), path);
}

}  // namespace imitate
