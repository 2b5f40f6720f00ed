#pragma once
// The parallel schedule of 3D error diffusion: the layers of a slab run as
// a wavefront, band by band, with two layers in flight. Layer z reads a
// cell of the error plane once layer z-1 is done sending to it (layer z-1
// has finished the row after it), and starts only once layer
// z-kLayersInFlight has finished, since it continues that layer's debt and
// reuses its buffers. Bands that are ready at the same time touch disjoint
// rows of the plane and run in parallel. The dependencies, not the
// schedule, fix every value, so the output is the same for any number of
// threads.
#include <functional>
#include <vector>

namespace openfab::dither {

// Changing it changes the output (the debt's path through the layers).
inline constexpr int kLayersInFlight = 2;

struct WavefrontBand {
  int layer, y0, y1;  // rows [y0, y1) of a layer of the slab
};
// The bands whose inputs are complete when `done[z]` rows of each layer z
// (of `rows`) are finished: one round of the schedule, whose bands may run
// at the same time. Never empty while a layer is unfinished.
std::vector<WavefrontBand> readyBands(const std::vector<int>& done, int rows, int band);

// Calls runBand(layer, y0, y1) for every band of `band` rows of `layers`
// layers of `rows` rows, in an order meeting the dependencies above; calls
// for different layers may run concurrently.
void runLayerWavefront(int layers, int rows, int band, const std::function<void(int, int, int)>& runBand);

}  // namespace openfab::dither
