#pragma once
// The World panel: the fab world as a tree (printer, materials with their
// colours, shapes, objects with their priorities, fablets, textures) and,
// for the selected object, editors for its priority, position, material
// and every uniform its fablet declares (numbers and vectors; material and
// texture pickers), set or not. Edits go to the WorldDocument at once.
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include <QWidget>
#include <nlohmann/json.hpp>

#include "ui/window/declared_uniforms.h"

class QFormLayout;
class QGroupBox;
class QTreeWidget;
class QTreeWidgetItem;

namespace openfab::ui {

class WorldDocument;

class WorldPanel : public QWidget {
  Q_OBJECT

 public:
  WorldPanel(WorldDocument& document, QWidget* parent = nullptr);

  void selectObject(int object);
  int selectedObject() const { return selected_; }
  QTreeWidget* tree() const { return tree_; }
  // The property editors of the selected object, by name ("priority",
  // "x", "y", "z", "material", "uniform:<name>[<i>]" for numbers,
  // "uniform:<name>" for materials and textures, "set:<name>" for the
  // button that sets an unset uniform, "remove:<name>" for one that drops
  // a value the fablet does not declare), for tests and keyboard users.
  QWidget* editor(const QString& name) const;
  // The fablet's interface from a new good build (the editor's): the
  // panel lists every uniform it declares.
  void setFabletInterface(const std::filesystem::path& fablet, const nlohmann::json& reflection);

 Q_SIGNALS:
  void objectSelected(int object);
  void fabletSelected(const std::filesystem::path& fablet);

 private:
  void rebuildTree();
  void refreshTreeTexts();
  void rebuildObjectEditors();
  // Names of the selected object's uniform values (what its editors show).
  std::vector<std::string> uniformKeys() const;
  void addUniformEditors(int object);
  void addUniformEditor(int object, const DeclaredUniform& uniform, const nlohmann::json* value);
  // The declared uniforms of a fablet: from its last build, else compiled
  // from its current source; empty optional when it does not compile.
  const std::optional<std::vector<DeclaredUniform>>& interfaceOf(const std::filesystem::path& fablet);
  QTreeWidgetItem* group(const QString& title);

  WorldDocument& document_;
  QTreeWidget* tree_;
  QGroupBox* objectBox_;
  QFormLayout* form_;
  QTreeWidgetItem* objectsGroup_ = nullptr;
  int selected_ = -1;
  std::vector<std::string> shownKeys_;
  std::map<std::filesystem::path, std::optional<std::vector<DeclaredUniform>>> interfaces_;
};

}  // namespace openfab::ui
