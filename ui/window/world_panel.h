#pragma once
// The World panel: the fab world as a tree (printer, materials with their
// colours, shapes, objects with their priorities, fablets, textures) and,
// for the selected object, editors for its priority, position, material
// and uniform values (numbers and vectors; material and texture names).
// Edits go to the WorldDocument at once.
#include <filesystem>

#include <QWidget>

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
  // "uniform:<name>" for names), for tests and
  // keyboard users.
  QWidget* editor(const QString& name) const;

 Q_SIGNALS:
  void objectSelected(int object);
  void fabletSelected(const std::filesystem::path& fablet);

 private:
  void rebuildTree();
  void refreshTreeTexts();
  void rebuildObjectEditors();
  void addUniformEditors(int object);
  QTreeWidgetItem* group(const QString& title);

  WorldDocument& document_;
  QTreeWidget* tree_;
  QGroupBox* objectBox_;
  QFormLayout* form_;
  QTreeWidgetItem* objectsGroup_ = nullptr;
  int selected_ = -1;
};

}  // namespace openfab::ui
