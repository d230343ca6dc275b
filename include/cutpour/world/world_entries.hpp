#pragma once
/// The objects of a world as every result reports them (docs/formats.md, "World entries"): one
/// JSON object per object, {"name", "type", "position": [x, y, z], "orientation": [qx, qy, qz,
/// qw], "size": [x, y, z], "supported_by", "held_by"}, numbers rounded to 1e-6 so that the
/// same world prints the same text.
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/world/world.hpp"

namespace cutpour {

nlohmann::json world_entry(const ObjectState& object);
/// One world_entry() per object, in the given order.
nlohmann::json world_entries(const std::vector<ObjectState>& objects);

}  // namespace cutpour
