// The built-in robots' URDF and SRDF text (collision/robots/), embedded into the library at
// build time by collision/CMakeLists.txt (the generated embedded_robots.cpp). Internal to
// imitate::collision.
#pragma once

#include <string_view>

namespace imitate::detail {

std::string_view pandaUrdf();  ///< collision/robots/panda/panda.urdf
std::string_view pandaSrdf();  ///< collision/robots/panda/panda.srdf

}  // namespace imitate::detail
