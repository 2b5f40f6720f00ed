#pragma once
// The File > Open Recent list, kept in QSettings ("recentFiles"), most
// recent first, without duplicates or files that no longer exist.
#include <QStringList>

namespace openfab::ui {

inline constexpr int kMaxRecentFiles = 8;

QStringList recentFiles();
void addRecentFile(const QString& path);

}  // namespace openfab::ui
