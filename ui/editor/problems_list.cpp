#include "ui/editor/problems_list.h"

namespace openfab::ui {
namespace {
constexpr int kLineRole = Qt::UserRole;
constexpr int kColumnRole = Qt::UserRole + 1;
}  // namespace

ProblemsList::ProblemsList(QWidget* parent) : QListWidget(parent) {
  setAlternatingRowColors(true);
  // itemActivated covers double click and Enter, as the platform defines.
  connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    Q_EMIT problemActivated(item->data(kLineRole).toInt(), item->data(kColumnRole).toInt());
  });
}

void ProblemsList::setDiagnostics(const std::vector<EditorDiagnostic>& diagnostics) {
  clear();
  for (const auto& d : diagnostics) {
    auto* item = new QListWidgetItem(QString("%1:%2  %3").arg(d.line).arg(d.column).arg(d.message), this);
    item->setData(kLineRole, d.line);
    item->setData(kColumnRole, d.column);
    item->setForeground(QColor(180, 20, 20));
  }
}

}  // namespace openfab::ui
