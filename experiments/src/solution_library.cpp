// The solution library and its warm-start proposals (solution_library.hpp).
#include "imitate/experiments/solution_library.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "imitate/core/error.hpp"

namespace imitate {

using nlohmann::json;
namespace fs = std::filesystem;

ProposalKind parseProposalKind(const std::string& name) {
  if (name == "nearest") return ProposalKind::kNearest;
  if (name == "regression") return ProposalKind::kRegression;
  throw InputError("unknown warm-start proposal '" + name + "' (valid: nearest, regression)");
}

const char* toString(ProposalKind k) {
  return k == ProposalKind::kNearest ? "nearest" : "regression";
}

namespace {

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

void SolutionLibrary::add(StoredSolution s) {
  const std::string who = "solution " + s.instance + " (" + s.family + "/" + s.arm + ")";
  if (s.family.empty() || s.arm.empty()) throw InputError(who + ": needs a family and an arm");
  if (s.means.empty()) throw InputError(who + ": no means");
  if (!finite(s.features) || !finite(s.means) || !finite(s.start))
    throw InputError(who + ": a value is not finite");
  for (const auto& e : entries_) {
    if (e.family != s.family || e.arm != s.arm) continue;
    if (e.features.size() != s.features.size())
      throw InputError(who + ": " + std::to_string(s.features.size()) +
                       " features, but the library's entries of that family and arm have " +
                       std::to_string(e.features.size()) +
                       " (the family's layout varies: a random count?)");
    if (e.means.size() != s.means.size())
      throw InputError(who + ": " + std::to_string(s.means.size()) + " means, the library's " +
                       std::to_string(e.means.size()));
    break;
  }
  entries_.push_back(std::move(s));
}

long SolutionLibrary::count(const std::string& family, const std::string& arm) const {
  return std::count_if(entries_.begin(), entries_.end(),
                       [&](const StoredSolution& e) { return e.family == family && e.arm == arm; });
}

Eigen::VectorXd SolutionLibrary::propose(const std::string& family, const std::string& arm,
                                         const std::vector<double>& x, ProposalKind kind,
                                         int* nearest) const {
  std::vector<int> idx;
  for (size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].family == family && entries_[i].arm == arm) idx.push_back(static_cast<int>(i));
  if (idx.empty())
    throw InputError("solution library: no entry for family '" + family + "' and arm '" + arm +
                     "'");
  const size_t d = entries_[static_cast<size_t>(idx[0])].features.size();
  if (x.size() != d)
    throw InputError("solution library: " + std::to_string(x.size()) +
                     " features given, the entries have " + std::to_string(d));
  if (!finite(x)) throw InputError("solution library: a feature is not finite");
  const int n = static_cast<int>(idx.size());
  const int p = static_cast<int>(entries_[static_cast<size_t>(idx[0])].means.size());
  // Features scaled by their spread over the entries.
  Eigen::MatrixXd F(static_cast<Eigen::Index>(d), n);
  Eigen::MatrixXd Y(p, n);
  for (int j = 0; j < n; ++j) {
    const StoredSolution& e = entries_[static_cast<size_t>(idx[static_cast<size_t>(j)])];
    for (size_t a = 0; a < d; ++a) F(static_cast<Eigen::Index>(a), j) = e.features[a];
    for (int a = 0; a < p; ++a) Y(a, j) = e.means[static_cast<size_t>(a)];
  }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(d));
  for (Eigen::Index a = 0; a < F.rows(); ++a) {
    const double mean = F.row(a).mean();
    const double sd = n > 1 ? std::sqrt((F.row(a).array() - mean).square().sum() / (n - 1)) : 0.0;
    const double scale = sd > 1e-12 ? sd : 1.0;
    F.row(a) /= scale;
    q[a] /= scale;
  }
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  // The nearest entry; among equally near ones (the same instance solved by several methods)
  // a verified one, then the one found in fewer trials, then the first stored.
  auto rank = [&](int j) {
    const StoredSolution& e = entries_[static_cast<size_t>(idx[static_cast<size_t>(j)])];
    return std::make_tuple(!e.verified, e.trials);
  };
  for (int j = 0; j < n; ++j) {
    const double dist = (F.col(j) - q).squaredNorm();
    if (dist < best_d || (dist == best_d && rank(j) < rank(best))) {
      best_d = dist;
      best = j;
    }
  }
  if (nearest) *nearest = idx[static_cast<size_t>(best)];
  if (kind == ProposalKind::kNearest || n == 1) return Y.col(best);
  // Gaussian-process posterior mean around the entries' mean.
  std::vector<double> pair;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) pair.push_back((F.col(i) - F.col(j)).norm());
  std::nth_element(pair.begin(), pair.begin() + static_cast<long>(pair.size() / 2), pair.end());
  double ell = pair[pair.size() / 2];
  if (!(ell > 1e-12)) ell = 1.0;
  Eigen::MatrixXd K(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      K(i, j) = std::exp(-0.5 * (F.col(i) - F.col(j)).squaredNorm() / (ell * ell));
  K.diagonal().array() += 1e-9;
  Eigen::VectorXd k(n);
  for (int j = 0; j < n; ++j) k[j] = std::exp(-0.5 * (F.col(j) - q).squaredNorm() / (ell * ell));
  const Eigen::VectorXd mu = Y.rowwise().mean();
  const Eigen::MatrixXd centred = Y.colwise() - mu;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(K);
  const Eigen::VectorXd w = ldlt.solve(k);
  return mu + centred * w;
}

std::string SolutionLibrary::toJsonLines() const {
  std::string out;
  for (const auto& e : entries_)
    out += json({{"format", "imitate-solution/1"},
                 {"family", e.family},
                 {"arm", e.arm},
                 {"instance", e.instance},
                 {"method", e.method},
                 {"features", e.features},
                 {"start", e.start},
                 {"means", e.means},
                 {"trials", e.trials},
                 {"verified", e.verified}})
               .dump() +
           "\n";
  return out;
}

void SolutionLibrary::save(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path + ": cannot write the solution library");
    out << toJsonLines();
    if (!out) throw InputError(path + ": write failed");
  }
  fs::rename(tmp, path);
}

SolutionLibrary SolutionLibrary::parse(const std::string& text, const std::string& source) {
  SolutionLibrary lib;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(n);
    StoredSolution s;
    try {
      const json j = json::parse(line);
      if (j.value("format", "") != "imitate-solution/1")
        throw InputError(where + ": not an imitate-solution/1 line");
      s.family = j.at("family").get<std::string>();
      s.arm = j.at("arm").get<std::string>();
      s.instance = j.value("instance", "");
      s.method = j.value("method", "");
      s.features = j.at("features").get<std::vector<double>>();
      s.start = j.value("start", std::vector<double>());
      s.means = j.at("means").get<std::vector<double>>();
      if (j.contains("trials")) {
        // (A number too large for an integer parses as a double, whose cast would overflow.)
        const auto& t = j.at("trials");
        if (!t.is_number_integer() ||
            (t.is_number_unsigned() &&
             t.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long>::max())))
          throw InputError(where + ": \"trials\" must be a whole number that fits a long");
        s.trials = t.get<long>();
      }
      s.verified = j.value("verified", false);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(where + ": not a solution line (" + e.what() + ")");
    }
    try {
      lib.add(std::move(s));
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  return lib;
}

SolutionLibrary SolutionLibrary::load(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": cannot open solution library");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

}  // namespace imitate
