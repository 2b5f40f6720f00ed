#include "ui/window/recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace openfab::ui {

QStringList recentFiles() {
  QStringList files = QSettings().value("recentFiles").toStringList();
  files.erase(std::remove_if(files.begin(), files.end(), [](const QString& f) { return !QFileInfo::exists(f); }),
              files.end());
  return files;
}

void addRecentFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = recentFiles();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings().setValue("recentFiles", files);
}

}  // namespace openfab::ui
