#include "RecentFiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace follicle::gui
{
namespace
{
const char* const kKey = "recentFiles";
} // namespace

RecentFiles::RecentFiles(QMenu* menu, QObject* parent)
  : QObject(parent)
  , menu_(menu)
{
  rebuild();
}

void RecentFiles::add(const QString& path)
{
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList recent = paths();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaximum)
  {
    recent.removeLast();
  }
  QSettings().setValue(kKey, recent);
  rebuild();
}

QStringList RecentFiles::paths() const
{
  return QSettings().value(kKey).toStringList();
}

void RecentFiles::rebuild()
{
  menu_->clear();
  const QStringList recent = paths();
  for (const QString& path : recent)
  {
    menu_->addAction(path, this, [this, path] { emit chosen(path); });
  }
  menu_->setEnabled(!recent.isEmpty());
}
} // namespace follicle::gui
