#pragma once
/// Which sizes suit which collision shape: checked for a knowledge type's size and for a scene
/// object's own size alike.
#include <string>

#include "cutpour/knowledge/knowledge.hpp"

namespace cutpour {

/// Why `size` does not suit `shape` ("" when it does). A cylinder stands along z, so its size's
/// x and y are its diameter and must be equal (within 1 mm): a lying cylinder would roll off
/// every counter, so it is not offered, and a box serves for lying or flat objects.
std::string shape_size_problem(ShapeKind shape, const Vec3& size);

}  // namespace cutpour
