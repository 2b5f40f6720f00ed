#include "ui/window/world_document.h"

#include <QFile>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/world/world_file.h"

namespace openfab::ui {

WorldDocument::WorldDocument(QObject* parent) : QObject(parent) {}

void WorldDocument::open(const std::filesystem::path& path) {
  world::FabWorld loaded = world::loadFabWorld(path);
  world_ = std::move(loaded);
  fabletEdits_.clear();
  setModified(false);
  Q_EMIT worldReplaced();
  Q_EMIT worldChanged();
}

void WorldDocument::saveAs(const std::filesystem::path& path) {
  if (path.empty()) throw InputError("save", "the world has no file name yet; use Save As");
  for (const auto& [fablet, text] : fabletEdits_) writeFileAtomically(fablet, text.toStdString());
  world::FabWorld saved = world_;
  saved.file = std::filesystem::absolute(path);
  world::saveFabWorld(saved, saved.file);
  world_.file = saved.file;
  setModified(false);
}

std::shared_ptr<const world::FabWorld> WorldDocument::snapshot() const {
  return std::make_shared<const world::FabWorld>(world_);
}

world::Object& WorldDocument::object(int index) {
  if (index < 0 || index >= int(world_.objects.size()))
    throw InputError("objects[" + std::to_string(index) + "]", "no such object");
  return world_.objects[index];
}

void WorldDocument::setObjectPriority(int index, int priority) {
  world::Object& o = object(index);
  if (o.priority == priority) return;
  o.priority = priority;
  edited();
}

void WorldDocument::setObjectTranslation(int index, const glm::dvec3& translationMm) {
  world::Object& o = object(index);
  const glm::dvec3 current(o.transform[3]);
  if (current == translationMm) return;
  o.transform[3] = glm::dvec4(translationMm, 1.0);
  edited();
}

void WorldDocument::setObjectMaterial(int index, int materialId) {
  world::Object& o = object(index);
  if (!world_.findMaterial(materialId))
    throw InputError("objects[" + std::to_string(index) + "] material", "unknown material id " + std::to_string(materialId));
  if (o.materialId == materialId) return;
  o.materialId = materialId;
  edited();
}

void WorldDocument::setUniform(int index, const std::string& name, const nlohmann::json& value) {
  world::Object& o = object(index);
  if (!o.fablet) throw InputError(o.name + " fablet", "the object has no fablet");
  if (o.fablet->uniforms.value(name, nlohmann::json()) == value) return;
  o.fablet->uniforms[name] = value;
  edited();
}

void WorldDocument::setDither(const std::string& method) {
  if (world_.render.dither == method) return;
  world_.render.dither = method;
  edited();
}

void WorldDocument::removeUniform(int index, const std::string& name) {
  world::Object& o = object(index);
  if (!o.fablet || !o.fablet->uniforms.contains(name)) return;
  o.fablet->uniforms.erase(name);
  edited();
}

QString WorldDocument::fabletSource(const std::filesystem::path& fablet) const {
  if (auto it = fabletEdits_.find(fablet); it != fabletEdits_.end()) return it->second;
  QFile file(QString::fromStdString(fablet.string()));
  if (!file.open(QIODevice::ReadOnly))
    throw InputError(fablet.string(), "cannot read the fablet: " + file.errorString().toStdString());
  return QString::fromUtf8(file.readAll());
}

void WorldDocument::setFabletSource(const std::filesystem::path& fablet, const QString& text) {
  fabletEdits_[fablet] = text;
  setModified(true);
}

void WorldDocument::edited() {
  setModified(true);
  Q_EMIT worldChanged();
}

void WorldDocument::setModified(bool modified) {
  if (modified_ == modified) return;
  modified_ = modified;
  Q_EMIT modifiedChanged(modified);
}

}  // namespace openfab::ui
