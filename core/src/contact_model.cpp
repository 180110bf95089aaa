#include "imitate/core/contact_model.hpp"

#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

bool ContactModel::motionFree(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
                              const Eigen::Ref<const Eigen::VectorXd>& to, double resolution,
                              Eigen::Ref<Eigen::VectorXd> scratch) const {
  if (!(resolution > 0.0) || from.size() != to.size() || scratch.size() != from.size())
    throw std::invalid_argument(
        "ContactModel::motionFree: resolution must be > 0 m and from, to, scratch of one size");
  const double bound = displacementBound(from, to);
  if (!std::isfinite(bound)) return false;
  const int sub = std::max(1, static_cast<int>(std::ceil(bound / resolution)));
  for (int i = 1; i <= sub; ++i) {
    scratch = from + (static_cast<double>(i) / sub) * (to - from);
    if (collides(ws, scratch)) return false;
  }
  return true;
}

}  // namespace imitate
