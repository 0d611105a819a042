#include "sim/scene.h"

namespace vkp::sim {

int Scene::add_material(const Material& m) {
  materials.push_back(m);
  return static_cast<int>(materials.size()) - 1;
}

int Scene::add(Primitive p, int material, int owner) {
  p.material = material;
  p.owner = owner;
  prims.push_back(p);
  return static_cast<int>(prims.size()) - 1;
}

}  // namespace vkp::sim
