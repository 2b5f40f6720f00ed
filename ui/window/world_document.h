#pragma once
// The open fab world as the Studio edits it: the world itself, its file,
// the edited text of its fablets, and whether anything is unsaved. Every
// edit goes through here and is announced with worldChanged(), which the
// views and the preview follow. The UI holds no other copy of the world.
#include <filesystem>
#include <map>
#include <memory>

#include <QObject>
#include <QString>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/world/fab_world.h"

namespace openfab::ui {

class WorldDocument : public QObject {
  Q_OBJECT

 public:
  explicit WorldDocument(QObject* parent = nullptr);

  // Throws InputError (file:line:col or object and field) on bad input;
  // the current world is kept then.
  void open(const std::filesystem::path& path);
  // Writes the world and every edited fablet, atomically.
  void saveAs(const std::filesystem::path& path);
  void save() { saveAs(world_.file); }

  const world::FabWorld& world() const { return world_; }
  const std::filesystem::path& path() const { return world_.file; }
  bool hasFile() const { return !world_.file.empty(); }
  bool isModified() const { return modified_; }
  // A copy for a worker thread; meshes are shared, not copied.
  std::shared_ptr<const world::FabWorld> snapshot() const;

  // Edits; each takes effect at once (worldChanged) and marks the document
  // modified. Object indices are into world().objects.
  void setObjectPriority(int object, int priority);
  void setObjectTranslation(int object, const glm::dvec3& translationMm);
  void setObjectMaterial(int object, int materialId);
  void setUniform(int object, const std::string& name, const nlohmann::json& value);
  // The print's dither method (render.dither), which the preview shows.
  void setDither(const std::string& method);
  // Drops a value the fablet does not declare (binding would reject it).
  void removeUniform(int object, const std::string& name);

  // Fablet sources, by file: the edited text, or the file's on first use.
  QString fabletSource(const std::filesystem::path& fablet) const;
  void setFabletSource(const std::filesystem::path& fablet, const QString& text);

 Q_SIGNALS:
  void worldChanged();
  // A new world was opened (views reset their cameras).
  void worldReplaced();
  void modifiedChanged(bool modified);

 private:
  world::Object& object(int index);
  void edited();
  void setModified(bool modified);

  world::FabWorld world_;
  std::map<std::filesystem::path, QString> fabletEdits_;
  bool modified_ = false;
};

}  // namespace openfab::ui
