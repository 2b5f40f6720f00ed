#include "ui/preview/slice_preview.h"

#include <algorithm>
#include <cstdlib>

#include <QtConcurrent/QtConcurrentRun>

#include "core/common/error.h"

namespace openfab::ui {

SlicePreview::SlicePreview(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
    running_.reset();
    schedule();
  });
}

SlicePreview::~SlicePreview() {
  // The worker posts back to this object; it must be finished first.
  if (running_) running_->cancel->cancel();
  watcher_.waitForFinished();
}

void SlicePreview::setWorld(std::shared_ptr<const world::FabWorld> world, engine::StageFactory stages) {
  world_ = std::move(world);
  stages_ = std::move(stages);
  session_ = std::make_shared<Session>();
  ++generation_;
  cache_.clear();
  layerCount_ = 0;
  schedule();
}

void SlicePreview::showLayer(int layer) {
  visible_ = std::max(0, layerCount_ > 0 ? std::min(layer, layerCount_ - 1) : layer);
  if (auto hit = cached(visible_)) Q_EMIT sliceReady(hit);
  evictFarSlices();
  schedule();
}

std::shared_ptr<const SliceResult> SlicePreview::cached(int layer) const {
  auto it = cache_.find(layer);
  return it == cache_.end() ? nullptr : it->second;
}

std::vector<int> SlicePreview::wantedLayers() const {
  std::vector<int> layers{visible_};
  for (int d = 1; d <= kPrefetchRadius; ++d) {
    layers.push_back(visible_ + d);
    layers.push_back(visible_ - d);
  }
  std::erase_if(layers, [this](int l) {
    return l < 0 || (layerCount_ > 0 && l >= layerCount_) || cache_.count(l) > 0;
  });
  return layers;
}

void SlicePreview::schedule() {
  if (!world_) return;
  const std::vector<int> wanted = wantedLayers();
  if (running_) {
    // Work in flight for this generation that still covers the visible
    // layer (or only prefetches what is still wanted) is kept.
    const bool current = running_->generation == generation_;
    const auto& inFlight = running_->layers;
    const bool coversVisible = std::find(inFlight.begin(), inFlight.end(), visible_) != inFlight.end();
    const bool visibleDone = cache_.count(visible_) > 0;
    if (!current || (!coversVisible && !visibleDone)) running_->cancel->cancel();
    return;  // the watcher's finished() schedules again
  }
  if (wanted.empty() || failedGeneration_ == generation_) return;
  Job job{generation_, session_, world_, stages_, wanted, std::make_shared<CancelToken>(),
          countedGeneration_ == generation_ ? layerCount_ : 0};
  running_ = job;
  watcher_.setFuture(QtConcurrent::run([job, this] { runJob(job, this); }));
}

void SlicePreview::runJob(const Job& job, SlicePreview* self) {
  const std::uint64_t generation = job.generation;
  try {
    auto publish = [self, generation](int count, bool rendered) {
      QMetaObject::invokeMethod(self, [self, generation, count, rendered] {
        if (generation != self->generation_) return;
        if (rendered) self->countedGeneration_ = generation;
        if (count == self->layerCount_) return;
        self->layerCount_ = count;
        Q_EMIT self->layerCountChanged(count);
        if (self->visible_ >= count) self->showLayer(count - 1);
      }, Qt::QueuedConnection);
    };
    // Until the print is placed, the mesh extent (cheap); a displaced
    // surface can reach further, and placement gives the real count.
    int count = job.knownCount;
    if (!job.session->print) {
      if (count == 0) publish(count = printLayerCount(*job.world), false);
      job.session->world = job.world;
      job.session->print = std::make_unique<PreviewSession>(*job.world, job.stages, *job.cancel);
    }
    publish(count = job.session->print->layerCount(), true);
    for (int layer : job.layers) {
      job.cancel->throwIfCancelled();
      if (layer >= count) continue;
      auto rendered = std::make_shared<SliceResult>(job.session->print->renderSlice(layer, *job.cancel));
      rendered->generation = generation;
      std::shared_ptr<const SliceResult> slice = std::move(rendered);
      QMetaObject::invokeMethod(self, [self, generation, slice] { self->deliver(generation, slice); },
                                Qt::QueuedConnection);
    }
  } catch (const CancelledError&) {
    // The user moved on; the next job is scheduled when this one ends.
  } catch (const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    QMetaObject::invokeMethod(self, [self, generation, message] {
      if (generation != self->generation_) return;
      self->failedGeneration_ = generation;
      Q_EMIT self->renderFailed(message);
    }, Qt::QueuedConnection);
  }
}

void SlicePreview::deliver(std::uint64_t generation, std::shared_ptr<const SliceResult> slice) {
  if (generation != generation_) return;
  cache_[slice->layer] = slice;
  Q_EMIT sliceCached(slice);
  if (slice->layer == visible_) Q_EMIT sliceReady(slice);
  evictFarSlices();
}

void SlicePreview::evictFarSlices() {
  std::erase_if(cache_, [this](const auto& entry) { return std::abs(entry.first - visible_) > 2 * kPrefetchRadius; });
}

}  // namespace openfab::ui
