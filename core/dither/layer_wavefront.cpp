#include "core/dither/layer_wavefront.h"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace openfab::dither {

std::vector<WavefrontBand> readyBands(const std::vector<int>& done, int rows, int band) {
  std::vector<WavefrontBand> ready;
  for (int z = 0; z < int(done.size()); ++z) {
    if (done[z] == rows) continue;
    const int y1 = std::min(done[z] + band, rows);
    // Layer z-1 sends to rows y-1..y+1 of the plane from row y.
    if (z > 0 && done[z - 1] < std::min(y1 + 1, rows)) continue;
    if (done[z] == 0 && z >= kLayersInFlight && done[z - kLayersInFlight] < rows) continue;
    ready.push_back({z, done[z], y1});
  }
  return ready;
}

void runLayerWavefront(int layers, int rows, int band, const std::function<void(int, int, int)>& runBand) {
  std::vector<int> done(layers, 0);  // rows finished per layer
  while (layers > 0 && done.back() < rows) {
    // The lowest unfinished layer is always ready, so every round progresses.
    const std::vector<WavefrontBand> ready = readyBands(done, rows, band);
    tbb::parallel_for(std::size_t(0), ready.size(), [&](std::size_t i) {
      runBand(ready[i].layer, ready[i].y0, ready[i].y1);
    });
    for (const WavefrontBand& b : ready) done[b.layer] = b.y1;
  }
}

}  // namespace openfab::dither
