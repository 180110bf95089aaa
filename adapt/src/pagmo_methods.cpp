#include "imitate/adapt/pagmo_methods.hpp"

#include <utility>

#include "imitate/core/error.hpp"
#include "pagmo_engine.hpp"

namespace imitate {

bool isPagmoAlgorithm(const std::string& name) { return name == "cmaes" || name == "xnes"; }

const OptionTable<PagmoOptions>& pagmoOptionTable() {
  static const OptionTable<PagmoOptions> table = [] {
    using R = OptionRange;
    OptionTable<PagmoOptions> t("pagmo");
    t.include(&PagmoOptions::explore, explorationOptionTable());
    // This struct's defaults differ from the shared table's (PI^BB, PoWER): say why here.
    t.help("isotropic",
           "sigma0 = sigma / box width (default, a quarter of the default box); false: the GMM's "
           "covariances x exploration (0.15 rad/s RMS on the default scene, ~3.4x smaller)");
    t.help(
        "sigma",
        "Isotropic initial step; default 0.5: a quarter of the default box's width (sigma0 "
        "0.25, CMA-ES's usual rule and the reference CMA-ES's); bound_radius / 2 for another box");
    t.help("exploration", "Scale of the GMM's conditional velocity covariances (isotropic=false)");
    t.real("bound_radius", &PagmoOptions::bound_radius, R::above(0.0), "rad/s",
           "Box: initial means +- radius");
    t.integer("population", &PagmoOptions::population, R::closed(0, 1e9), "",
              "Individuals per generation; 0: 4 + floor(3 ln P) (else >= 5)");
    t.flag("force_bounds", &PagmoOptions::force_bounds, "Clip samples into the box");
    t.real("xtol", &PagmoOptions::xtol, R::atLeast(0.0), "rad/s",
           "pagmo's step tolerance before a restart");
    t.check([](const PagmoOptions& o) {
      return o.population != 0 && o.population < 5
                 ? "population must be 0 (auto) or >= 5, got " + std::to_string(o.population)
                 : std::string();
    });
    return t;
  }();
  return table;
}

bool PagmoOptions::isValid(std::string* error) const {
  if (!isPagmoAlgorithm(algorithm)) {
    if (error) *error = "unknown pagmo algorithm '" + algorithm + "'; valid: cmaes, xnes";
    return false;
  }
  return pagmoOptionTable().validate(*this, error, algorithm);
}

void PagmoOptions::set(const std::string& key, const std::string& value) {
  pagmoOptionTable().set(*this, key, value, algorithm);
}

std::map<std::string, std::string> PagmoOptions::toMap() const {
  return pagmoOptionTable().toMap(*this);
}

PagmoMethod::PagmoMethod(PagmoOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

Summary PagmoMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  return detail::pagmoSolve(options_, problem, budget, rng);
}

}  // namespace imitate
