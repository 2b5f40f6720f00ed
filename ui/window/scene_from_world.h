#pragma once
// The 3D view's meshes for a fab world: every object's shape transformed
// into printer millimetres, coloured by its material (a fablet object by
// its first material uniform, else neutral grey).
#include <vector>

#include "core/world/fab_world.h"
#include "ui/vtk/scene_mesh.h"

namespace openfab::ui {

std::vector<SceneMesh> sceneMeshes(const world::FabWorld& world);

}  // namespace openfab::ui
