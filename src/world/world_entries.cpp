#include "cutpour/world/world_entries.hpp"

#include <cmath>

namespace cutpour {
namespace {

double rounded(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}

nlohmann::json numbers(std::initializer_list<double> values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

}  // namespace

nlohmann::json world_entry(const ObjectState& o) {
  const auto p = to_array(o.pose);
  nlohmann::json j = {{"name", o.name},
                      {"type", o.type},
                      {"position", numbers({p[0], p[1], p[2]})},
                      {"orientation", numbers({p[3], p[4], p[5], p[6]})},
                      {"size", numbers({o.size.x(), o.size.y(), o.size.z()})},
                      {"supported_by", o.supported_by},
                      {"held_by", o.held_by ? std::string(arm_name(*o.held_by)) : ""}};
  if (o.shape == ShapeKind::Container) j["liquid_ml"] = std::round(o.liquid_ml * 10) / 10;
  if (o.piece)
    j["piece"] = {{"whole", numbers({o.piece->whole.x(), o.piece->whole.y(), o.piece->whole.z()})},
                  {"from", rounded(o.piece->lo)},
                  {"to", rounded(o.piece->hi)}};
  if (o.piece && o.piece->cut_in_z()) {  // a wedge: its span in z as well
    j["piece"]["z_from"] = rounded(o.piece->z_bounds().x());
    j["piece"]["z_to"] = rounded(o.piece->z_bounds().y());
  }
  return j;
}

nlohmann::json world_entries(const std::vector<ObjectState>& objects) {
  nlohmann::json out = nlohmann::json::array();
  for (const ObjectState& o : objects) out.push_back(world_entry(o));
  return out;
}

}  // namespace cutpour
