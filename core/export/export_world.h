#pragma once
// One-call export of a fab world to a printer: what `openfab export` and
// the Studio's one-click export both run. The world is rendered on the
// profile's machine (its resolution, build volume and support material,
// with the world's model materials) into every format the profile names.
#include "core/engine/render.h"
#include "core/export/printer_export.h"

namespace openfab::exporter {

// `output.renderKey` is filled in from the world, profile and render
// options when empty. Throws InputError for bad input or unwritable output,
// CancelledError when render.cancel fires.
output::RenderStats exportWorld(world::FabWorld world, const PrinterProfile& profile, PrinterExportOptions output,
                                const engine::RenderOptions& render);

// The key of an export: a CRC-32 over everything that changes its bytes.
std::string exportRenderKey(const world::FabWorld& world, const PrinterProfile& profile,
                            const engine::RenderOptions& render);

}  // namespace openfab::exporter
