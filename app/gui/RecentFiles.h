#pragma once
/**
 * @file RecentFiles.h
 * @brief File > Recent Files: the last ten styles and meshes opened or saved, kept in the
 * application's settings.
 */
#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

namespace follicle::gui
{
/**
 * @class RecentFiles
 * @brief Fills @p menu with the recent files, newest first; choosing one emits `chosen`.
 */
class RecentFiles : public QObject
{
  Q_OBJECT
public:
  static constexpr int kMaximum = 10;

  explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

  /// Puts @p path (made absolute) first, drops its older entry and any beyond kMaximum.
  void add(const QString& path);
  /// The recent files, newest first (absolute paths).
  QStringList paths() const;

signals:
  void chosen(const QString& path);

private:
  void rebuild();

  QMenu* menu_ = nullptr;
};
} // namespace follicle::gui
