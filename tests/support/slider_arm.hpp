// A test arm with what the HOAP-3 lacks: a prismatic joint and rotated joint origins. A yaw, a
// pitch whose origin is turned by URDF rpy, a slide along its frame's x (0 to 0.15 m) and a
// wrist with another turned origin; capsules on the pitch, slide and wrist bodies and a sphere
// about the hand; a box, a sphere and a capsule around its reach, so that random walks keep
// coming near them. For the certificates' tests (the remainder's derivation claims a prismatic
// joint only adds slack).
#pragma once

#include <memory>

namespace imitate {
class CollisionWorld;
}  // namespace imitate

namespace imitate::test {

/// The arm, its four round links (no self pairs) and the three obstacles.
std::shared_ptr<const CollisionWorld> sliderArmWorld();

}  // namespace imitate::test
