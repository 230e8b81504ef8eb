#include "Autosave.h"

#include "StylingSession.h"

#include "hair/io/AtomicFile.h"
#include "hair/io/StyleIO.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTimer>

#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

namespace follicle::gui
{
Autosave::Autosave(const StylingSession& session, QString folder, QObject* parent)
  : QObject(parent)
  , session_(session)
  , folder_(std::move(folder))
  , timer_(new QTimer(this))
{
  if (folder_.isEmpty())
  {
    folder_ = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
  }
  timer_->setSingleShot(true);
  timer_->setInterval(1500);
  connect(timer_,
    &QTimer::timeout,
    this,
    [this]
    {
      if (session_.inStroke())
      {
        timer_->start();
        return;
      }
      saveNow();
    });
}

void Autosave::schedule()
{
  timer_->start();
}

void Autosave::markSaved()
{
  savedChange_ = session_.changeCount();
}

void Autosave::saveNow()
{
  if (!session_.ready() || session_.changeCount() == savedChange_ || !session_.modified())
  {
    return;
  }
  try
  {
    QDir().mkpath(folder_);
    hair::saveStyle(session_.style(), styleFile().toStdString());
    QJsonObject info;
    info["surface"] = QString::fromStdString(session_.surface().source);
    info["style"] = QString::fromStdString(session_.stylePath().string());
    hair::writeFileAtomically(
      (folder_ + "/session.json").toStdString(), QJsonDocument(info).toJson().toStdString());
    savedChange_ = session_.changeCount();
  }
  catch (const std::exception& e)
  {
    emit failed(QString::fromStdString(e.what()));
  }
}

void Autosave::clear()
{
  timer_->stop();
  // Only the files autosave writes: the folder may be one the user named.
  const std::filesystem::path dir = folder_.toStdString();
  std::error_code ignored;
  std::filesystem::remove(dir / "session.json", ignored);
  std::filesystem::remove(dir / "style.json", ignored);
  for (const std::string& name : { session_.style().placementFile,
         session_.style().colourFile,
         session_.style().combFile,
         session_.style().stiffnessFile,
         session_.style().ageingFile,
         session_.style().thicknessFile,
         session_.style().curlFile,
         session_.style().clumpFile,
         std::string("placement.png"),
         std::string("colour.png"),
         std::string("comb.png") })
  {
    if (!name.empty() && name.find("..") == std::string::npos)
    {
      std::filesystem::remove(dir / name, ignored);
    }
  }
}

std::optional<RecoveryRecord> Autosave::leftBehind() const
{
  QFile infoFile(folder_ + "/session.json");
  if (!infoFile.open(QIODevice::ReadOnly) || !QFileInfo::exists(styleFile()))
  {
    return std::nullopt;
  }
  const QJsonObject info = QJsonDocument::fromJson(infoFile.readAll()).object();
  return RecoveryRecord{ styleFile(), info["surface"].toString(), info["style"].toString() };
}
} // namespace follicle::gui
