#pragma once
// The armadillo world the benchmarks render: `mesh` stood up and fitted to
// `heightMm`, centred in a cubic build volume of side `volumeMm` and
// `liftMm` above the plate, at 300 DPI, with printer materials "a" and "b".
// The object is material "a" unless it gets a fablet.
#include <optional>
#include <string>

#include "core/geometry/mesh_reader.h"
#include "core/world/fab_world.h"
#include "core/world/transform.h"

namespace openfab::bench {

inline world::FabWorld armadilloWorld(const std::string& mesh, double heightMm, double volumeMm, double liftMm = 0,
                                      std::optional<world::FabletBinding> fablet = std::nullopt) {
  world::FabWorld w;
  w.printer.dpiX = w.printer.dpiY = 300;
  w.printer.layerThicknessMm = 25.4 / 300;
  w.printer.buildVolumeMm = {volumeMm, volumeMm, volumeMm};
  w.addMaterial(1, "a", {240, 240, 240});
  w.addMaterial(2, "b", {40, 40, 40});
  world::Object o;
  o.name = "armadillo";
  o.shape = w.addShape("armadillo", geometry::readMeshFile(mesh), mesh);
  const nlohmann::json transform = {{"rotate_deg", {90, 0, 0}},
                                    {"fit_height_mm", heightMm},
                                    {"place_at", {volumeMm / 2, volumeMm / 2}},
                                    {"translate", {0, 0, liftMm}}};
  o.transform = world::parseTransform(transform, *w.shapes[o.shape].mesh,
                                      world::JsonFields(nlohmann::json::object(), "bench"));
  if (fablet) o.fablet = std::move(fablet);
  else o.materialId = 1;
  w.addObject(o);
  return w;
}

}  // namespace openfab::bench
