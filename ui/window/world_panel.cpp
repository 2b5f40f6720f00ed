#include "ui/window/world_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "core/common/error.h"
#include "core/openfl/compiler.h"
#include "ui/editor/fablet_compiler.h"
#include "ui/window/world_document.h"

namespace openfab::ui {
namespace {

constexpr int kObjectRole = Qt::UserRole;
constexpr int kFabletRole = Qt::UserRole + 1;

QIcon swatch(const world::Rgb& c) {
  QPixmap pixmap(14, 14);
  pixmap.fill(QColor(c.r, c.g, c.b));
  return QIcon(pixmap);
}

QString priorityText(const world::Object& o) { return QObject::tr("priority %1").arg(o.priority); }

QDoubleSpinBox* millimetreBox(double value) {
  auto* box = new QDoubleSpinBox;
  box->setRange(-10000, 10000);
  box->setDecimals(3);
  box->setSingleStep(1.0);
  box->setSuffix(" mm");
  box->setValue(value);
  box->setKeyboardTracking(false);  // one edit per finished number, not per key
  return box;
}

}  // namespace

WorldPanel::WorldPanel(WorldDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), tree_(new QTreeWidget(this)), objectBox_(new QGroupBox(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("World"), tr("Details")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  splitter->addWidget(tree_);
  form_ = new QFormLayout(objectBox_);
  splitter->addWidget(objectBox_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  layout->addWidget(splitter);

  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const QVariant object = item->data(0, kObjectRole);
    if (object.isValid() && object.toInt() != selected_) {
      selected_ = object.toInt();
      rebuildObjectEditors();
      Q_EMIT objectSelected(selected_);
    }
    const QVariant fablet = item->data(0, kFabletRole);
    if (fablet.isValid()) Q_EMIT fabletSelected(std::filesystem::path(fablet.toString().toStdString()));
  });
  connect(&document_, &WorldDocument::worldReplaced, this, [this] {
    selected_ = -1;
    interfaces_.clear();
    rebuildTree();
    rebuildObjectEditors();
  });
  connect(&document_, &WorldDocument::worldChanged, this, [this] {
    refreshTreeTexts();
    // A uniform set or removed changes which editors the object has. Later,
    // not now: the edit may come from one of the editors being replaced.
    if (uniformKeys() != shownKeys_)
      QMetaObject::invokeMethod(this, [this] {
        if (uniformKeys() != shownKeys_) rebuildObjectEditors();
      }, Qt::QueuedConnection);
  });
  rebuildObjectEditors();
}

QTreeWidgetItem* WorldPanel::group(const QString& title) {
  auto* item = new QTreeWidgetItem(tree_, {title});
  QFont bold = item->font(0);
  bold.setBold(true);
  item->setFont(0, bold);
  item->setExpanded(true);
  return item;
}

void WorldPanel::rebuildTree() {
  tree_->clear();
  const world::FabWorld& w = document_.world();
  const world::Printer& p = w.printer;
  group(tr("Printer"))->setText(1, QString("%1: %2x%3 DPI, %4 mm layers, %5x%6x%7 mm")
                                       .arg(QString::fromStdString(p.name))
                                       .arg(p.dpiX).arg(p.dpiY).arg(p.layerThicknessMm)
                                       .arg(p.buildVolumeMm[0]).arg(p.buildVolumeMm[1]).arg(p.buildVolumeMm[2]));
  QTreeWidgetItem* materials = group(tr("Materials"));
  for (const world::Material& m : p.materials) {
    auto* item = new QTreeWidgetItem(materials, {QString::fromStdString(m.name), tr("id %1").arg(m.id)});
    item->setIcon(0, swatch(m.color));
    if (p.supportMaterialId == m.id) item->setText(1, tr("id %1, support").arg(m.id));
  }
  QTreeWidgetItem* shapes = group(tr("Shapes"));
  for (const world::Shape& s : w.shapes)
    new QTreeWidgetItem(shapes, {QString::fromStdString(s.name),
                                 tr("%1 triangles").arg(s.mesh ? s.mesh->triangles.size() : 0)});
  objectsGroup_ = group(tr("Objects"));
  std::set<std::filesystem::path> fablets;
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    const world::Object& o = w.objects[i];
    auto* item = new QTreeWidgetItem(objectsGroup_, {QString::fromStdString(o.name), priorityText(o)});
    item->setData(0, kObjectRole, int(i));
    if (o.materialId)
      if (const world::Material* m = w.findMaterial(*o.materialId)) item->setIcon(0, swatch(m->color));
    if (o.fablet) fablets.insert(o.fablet->path);
  }
  QTreeWidgetItem* fabletGroup = group(tr("Fablets"));
  for (const auto& f : fablets) {
    auto* item = new QTreeWidgetItem(fabletGroup, {QString::fromStdString(f.filename().string()),
                                                   QString::fromStdString(f.string())});
    item->setData(0, kFabletRole, QString::fromStdString(f.string()));
  }
  QTreeWidgetItem* textures = group(tr("Textures"));
  for (const world::Texture& t : w.textures)
    new QTreeWidgetItem(textures, {QString::fromStdString(t.name),
                                   tr("%1x%2, %3 channels").arg(t.width).arg(t.height).arg(t.channels)});
}

void WorldPanel::refreshTreeTexts() {
  if (!objectsGroup_) return;
  const auto& objects = document_.world().objects;
  for (int i = 0; i < objectsGroup_->childCount() && i < int(objects.size()); ++i) {
    QTreeWidgetItem* item = objectsGroup_->child(i);
    item->setText(1, priorityText(objects[i]));
    if (objects[i].materialId)
      if (const world::Material* m = document_.world().findMaterial(*objects[i].materialId))
        item->setIcon(0, swatch(m->color));
  }
}

void WorldPanel::selectObject(int object) {
  if (objectsGroup_ && object >= 0 && object < objectsGroup_->childCount())
    tree_->setCurrentItem(objectsGroup_->child(object));
}

QWidget* WorldPanel::editor(const QString& name) const {
  return objectBox_->findChild<QWidget*>(name);
}

std::vector<std::string> WorldPanel::uniformKeys() const {
  std::vector<std::string> keys;
  const auto& objects = document_.world().objects;
  if (selected_ >= 0 && selected_ < int(objects.size()) && objects[selected_].fablet)
    for (const auto& [name, value] : objects[selected_].fablet->uniforms.items()) keys.push_back(name);
  return keys;
}

void WorldPanel::rebuildObjectEditors() {
  while (form_->rowCount() > 0) form_->removeRow(0);
  shownKeys_ = uniformKeys();
  const auto& objects = document_.world().objects;
  if (selected_ < 0 || selected_ >= int(objects.size())) {
    objectBox_->setTitle(tr("Object"));
    form_->addRow(new QLabel(tr("Select an object to edit it.")));
    return;
  }
  const int index = selected_;
  const world::Object& o = objects[index];
  objectBox_->setTitle(tr("Object: %1").arg(QString::fromStdString(o.name)));

  auto* priority = new QSpinBox;
  priority->setObjectName("priority");
  priority->setRange(-1000000, 1000000);
  priority->setValue(o.priority);
  priority->setKeyboardTracking(false);
  priority->setToolTip(tr("Where objects overlap, the higher priority keeps the voxel"));
  connect(priority, &QSpinBox::valueChanged, this, [this, index](int v) { document_.setObjectPriority(index, v); });
  form_->addRow(tr("Priority"), priority);

  const glm::dvec3 t(o.transform[3]);
  QDoubleSpinBox* axes[3];
  for (int a = 0; a < 3; ++a) {
    axes[a] = millimetreBox(t[a]);
    axes[a]->setObjectName(QString("xyz").mid(a, 1));
  }
  for (int a = 0; a < 3; ++a)
    connect(axes[a], &QDoubleSpinBox::valueChanged, this, [this, index, axes] {
      document_.setObjectTranslation(index, {axes[0]->value(), axes[1]->value(), axes[2]->value()});
    });
  form_->addRow(tr("Position X"), axes[0]);
  form_->addRow(tr("Position Y"), axes[1]);
  form_->addRow(tr("Position Z"), axes[2]);

  if (o.materialId) {
    auto* material = new QComboBox;
    material->setObjectName("material");
    for (const world::Material& m : document_.world().printer.materials) {
      material->addItem(swatch(m.color), QString::fromStdString(m.name), m.id);
      if (m.id == *o.materialId) material->setCurrentIndex(material->count() - 1);
    }
    connect(material, &QComboBox::currentIndexChanged, this, [this, index, material](int i) {
      document_.setObjectMaterial(index, material->itemData(i).toInt());
    });
    form_->addRow(tr("Material"), material);
  }
  if (o.fablet) {
    form_->addRow(tr("Fablet"), new QLabel(QString::fromStdString(o.fablet->path.filename().string())));
    addUniformEditors(index);
  }
}

const std::optional<std::vector<DeclaredUniform>>& WorldPanel::interfaceOf(const std::filesystem::path& fablet) {
  if (auto it = interfaces_.find(fablet); it != interfaces_.end()) return it->second;
  std::optional<std::vector<DeclaredUniform>> declared;
  try {
    const CompileOutcome outcome = OpenflCompiler().compile(fablet.string(), document_.fabletSource(fablet).toStdString());
    if (outcome.build) declared = declaredUniforms(outcome.build->compiled->reflection);
  } catch (const InputError&) {
    // An unreadable fablet: the world's values stand in.
  }
  return interfaces_[fablet] = declared;
}

void WorldPanel::setFabletInterface(const std::filesystem::path& fablet, const nlohmann::json& reflection) {
  std::vector<DeclaredUniform> declared = declaredUniforms(reflection);
  auto& known = interfaces_[fablet];
  if (known == declared) return;
  known = std::move(declared);
  // Rebuilding takes the focus from an editor, so only when the selected
  // object's interface really changed.
  const auto& objects = document_.world().objects;
  if (selected_ >= 0 && selected_ < int(objects.size()) && objects[selected_].fablet &&
      objects[selected_].fablet->path == fablet)
    rebuildObjectEditors();
}

void WorldPanel::addUniformEditors(int index) {
  const world::Object& o = document_.world().objects[index];
  const nlohmann::json& values = o.fablet->uniforms;
  const auto& declared = interfaceOf(o.fablet->path);
  const std::vector<DeclaredUniform> uniforms = declared ? *declared : inferredUniforms(values, document_.world());
  for (const DeclaredUniform& u : uniforms)
    addUniformEditor(index, u, values.contains(u.name) ? &values.at(u.name) : nullptr);
  if (!declared) return;
  // Values the fablet does not declare: binding rejects them, so say so
  // and offer to drop them.
  for (const auto& [name, value] : values.items()) {
    if (std::any_of(uniforms.begin(), uniforms.end(), [&](const auto& u) { return u.name == name; })) continue;
    auto* remove = new QPushButton(tr("Remove"));
    remove->setObjectName(QString("remove:%1").arg(QString::fromStdString(name)));
    remove->setToolTip(tr("The fablet declares no uniform '%1'; the render stops until it is removed")
                           .arg(QString::fromStdString(name)));
    connect(remove, &QPushButton::clicked, this, [this, index, name = name] { document_.removeUniform(index, name); });
    form_->addRow(tr("%1 (not declared)").arg(QString::fromStdString(name)), remove);
  }
}

void WorldPanel::addUniformEditor(int index, const DeclaredUniform& u, const nlohmann::json* value) {
  const QString name = QString::fromStdString(u.name);
  const std::string key = u.name;
  const world::FabWorld& w = document_.world();
  QString label = name;
  QWidget* editor = nullptr;
  if (u.kind == DeclaredUniform::Kind::Material || u.kind == DeclaredUniform::Kind::Texture) {
    auto* box = new QComboBox;
    box->setObjectName("uniform:" + name);
    if (u.kind == DeclaredUniform::Kind::Material)
      for (const world::Material& m : w.printer.materials) box->addItem(swatch(m.color), QString::fromStdString(m.name));
    else
      for (const world::Texture& t : w.textures) box->addItem(QString::fromStdString(t.name));
    const QString current = value && value->is_string() ? QString::fromStdString(value->get<std::string>()) : QString();
    if (box->findText(current) < 0) box->insertItem(0, current.isEmpty() ? tr("(not set)") : tr("%1 (unknown)").arg(current));
    box->setCurrentIndex(std::max(0, box->findText(current)));
    connect(box, &QComboBox::activated, this, [this, index, key, box](int) {
      if (box->currentIndex() >= 0) document_.setUniform(index, key, box->currentText().toStdString());
    });
    editor = box;
  } else if (u.kind == DeclaredUniform::Kind::Number) {
    auto* row = new QWidget;
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    const nlohmann::json shown = value ? *value : u.initialValue(w);
    std::vector<QDoubleSpinBox*> boxes;
    for (int i = 0; i < u.components; ++i) {
      const nlohmann::json& c = u.components == 1 ? shown : shown.at(i);
      auto* box = new QDoubleSpinBox;
      box->setObjectName(QString("uniform:%1[%2]").arg(name).arg(i));
      const bool integer = u.scalar != 'f';
      box->setRange(u.scalar == 'b' || u.scalar == 'u' ? 0 : -1e9, u.scalar == 'b' ? 1 : 1e9);
      box->setDecimals(integer ? 0 : 4);
      box->setSingleStep(integer ? 1 : 0.1);
      box->setKeyboardTracking(false);
      box->setValue(c.is_boolean() ? double(c.get<bool>()) : c.is_number() ? c.get<double>() : 0.0);
      rowLayout->addWidget(box);
      boxes.push_back(box);
    }
    // The value as the binder expects it: floats, integers or booleans.
    auto current = [boxes, u] {
      auto component = [&](QDoubleSpinBox* b) {
        if (u.scalar == 'b') return nlohmann::json(b->value() != 0);
        if (u.scalar == 'f') return nlohmann::json(b->value());
        return nlohmann::json(static_cast<long long>(std::llround(b->value())));
      };
      if (boxes.size() == 1) return component(boxes[0]);
      nlohmann::json v = nlohmann::json::array();
      for (QDoubleSpinBox* b : boxes) v.push_back(component(b));
      return v;
    };
    for (QDoubleSpinBox* box : boxes)
      connect(box, &QDoubleSpinBox::valueChanged, this, [this, index, key, current] { document_.setUniform(index, key, current()); });
    if (!value) {
      // Shown values are only a suggestion until set.
      auto* set = new QPushButton(tr("Set"));
      set->setObjectName("set:" + name);
      connect(set, &QPushButton::clicked, this, [this, index, key, current] { document_.setUniform(index, key, current()); });
      rowLayout->addWidget(set);
    }
    editor = row;
  } else {
    editor = new QLabel(value ? QString::fromStdString(value->dump()) : tr("(not set; edit the world file)"));
  }
  editor->setToolTip(QString::fromStdString(u.type.empty() ? std::string("uniform") : u.type + " " + u.name));
  if (!value) label = tr("%1 (not set)").arg(name);
  form_->addRow(label, editor);
}

}  // namespace openfab::ui
