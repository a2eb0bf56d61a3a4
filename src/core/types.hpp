#pragma once
// Basic types shared by every part of Spume.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace Spume {

using scalar = double;
// Particle indices in hot loops: 32 bits halve the memory traffic of the
// neighbour lists; global ids that must survive a whole run are 64-bit.
using label = std::int32_t;
using globalId = std::int64_t;
using word = std::string;

// Vector fields always carry three components; in 2D the z component is zero
// and the dimension-templated loops never touch it.
using Vec3 = Eigen::Matrix<scalar, 3, 1>;

}  // namespace Spume
