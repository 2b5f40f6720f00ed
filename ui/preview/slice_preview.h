#pragma once
// Slice-by-slice preview scheduling. The visible layer is rendered first,
// on a worker thread so the UI never waits; then its neighbours are
// prefetched, nearest first. Moving to another layer cancels the work in
// flight (CancelToken) unless it is the layer now wanted. An edit of the
// world starts a new generation: cached slices are dropped and only the
// visible layer and its neighbours are rendered again, never the whole
// print. A generation places its print once (PreviewSession), on the
// worker, and every slice of it renders just its layer. Results are
// delivered on the UI thread.
#include <map>
#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "core/common/cancel.h"
#include "core/engine/placed_object.h"
#include "core/world/fab_world.h"
#include "ui/preview/preview_session.h"
#include "ui/preview/slice_result.h"

namespace openfab::ui {

class SlicePreview : public QObject {
  Q_OBJECT

 public:
  explicit SlicePreview(QObject* parent = nullptr);
  ~SlicePreview() override;

  // Neighbours prefetched on each side of the visible layer.
  static constexpr int kPrefetchRadius = 2;

  // A new world state (an edit or a newly opened file). The world is
  // shared read-only with the worker; the caller hands over a snapshot.
  void setWorld(std::shared_ptr<const world::FabWorld> world, engine::StageFactory stages);
  void showLayer(int layer);

  int visibleLayer() const { return visible_; }
  // Bumped by every setWorld; a slice of an older generation is stale.
  std::uint64_t generation() const { return generation_; }
  // Known once the first slice of a generation is rendered; 0 before.
  int layerCount() const { return layerCount_; }
  std::shared_ptr<const SliceResult> cached(int layer) const;

 Q_SIGNALS:
  // The visible layer's slice (fresh, or from the prefetch cache).
  void sliceReady(std::shared_ptr<const openfab::ui::SliceResult> slice);
  // Every slice rendered (visible or prefetched), e.g. for the support map,
  // which compares a layer with the one below it.
  void sliceCached(std::shared_ptr<const openfab::ui::SliceResult> slice);
  void layerCountChanged(int layerCount);
  void renderFailed(const QString& message);

 private:
  // The generation's placed print, made by its first job. Jobs run one at
  // a time, each after the last one finished, so they share it unlocked.
  struct Session {
    std::shared_ptr<const world::FabWorld> world;  // what print reads
    std::unique_ptr<PreviewSession> print;
  };
  struct Job {
    std::uint64_t generation = 0;
    std::shared_ptr<Session> session;
    std::shared_ptr<const world::FabWorld> world;
    engine::StageFactory stages;
    std::vector<int> layers;  // visible first, then neighbours
    std::shared_ptr<CancelToken> cancel;
    int knownCount = 0;       // the print's slice count, once a slice of this generation told it
  };

  void schedule();
  std::vector<int> wantedLayers() const;
  void deliver(std::uint64_t generation, std::shared_ptr<const SliceResult> slice);
  void evictFarSlices();
  static void runJob(const Job& job, SlicePreview* self);

  std::shared_ptr<const world::FabWorld> world_;
  engine::StageFactory stages_;
  std::shared_ptr<Session> session_;
  std::uint64_t generation_ = 0;
  // A generation whose render failed is not retried until the next edit.
  std::uint64_t failedGeneration_ = 0;
  // The generation whose rendered slices gave layerCount_ (a displaced
  // surface can make the print taller than the mesh extent).
  std::uint64_t countedGeneration_ = 0;
  int visible_ = 0;
  int layerCount_ = 0;
  std::map<int, std::shared_ptr<const SliceResult>> cache_;
  std::optional<Job> running_;
  QFutureWatcher<void> watcher_;
};

}  // namespace openfab::ui
