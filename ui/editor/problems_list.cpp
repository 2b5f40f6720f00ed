#include "ui/editor/problems_list.h"

namespace openfab::ui {
namespace {
constexpr int kLineRole = Qt::UserRole;
constexpr int kColumnRole = Qt::UserRole + 1;
const QColor kErrorColour(180, 20, 20);
}  // namespace

ProblemsList::ProblemsList(QWidget* parent) : QListWidget(parent) {
  setAlternatingRowColors(true);
  // itemActivated covers double click and Enter, as the platform defines.
  connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const QVariant line = item->data(kLineRole);
    if (line.isValid()) Q_EMIT problemActivated(line.toInt(), item->data(kColumnRole).toInt());
  });
}

void ProblemsList::setDiagnostics(const std::vector<EditorDiagnostic>& diagnostics) {
  diagnostics_ = diagnostics;
  rebuild();
}

void ProblemsList::setRuntimeProblem(const QString& message) {
  if (message == runtimeProblem_) return;
  runtimeProblem_ = message;
  rebuild();
}

void ProblemsList::rebuild() {
  clear();
  for (const auto& d : diagnostics_) {
    auto* item = new QListWidgetItem(QString("%1:%2  %3").arg(d.line).arg(d.column).arg(d.message), this);
    item->setData(kLineRole, d.line);
    item->setData(kColumnRole, d.column);
    item->setForeground(kErrorColour);
  }
  if (!runtimeProblem_.isEmpty()) {
    auto* item = new QListWidgetItem(tr("runtime  %1").arg(runtimeProblem_), this);
    item->setToolTip(runtimeProblem_);
    item->setForeground(kErrorColour);
  }
}

}  // namespace openfab::ui
