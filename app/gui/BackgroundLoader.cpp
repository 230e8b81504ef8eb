#include "BackgroundLoader.h"

#include <QMetaObject>

#include <memory>

namespace follicle::gui
{
BackgroundLoader::BackgroundLoader(QObject* parent)
  : QObject(parent)
{
}

BackgroundLoader::~BackgroundLoader()
{
  // Before QObject's destructor, which drops what the worker posted here.
  loader_.cancel();
  loader_.wait();
}

bool BackgroundLoader::start(const LoadRequest& request, int threads)
{
  if (busy_ ||
    !loader_.start(
      request,
      threads,
      [this](int percent)
      {
        QMetaObject::invokeMethod(
          this, [this, percent] { emit progressed(percent); }, Qt::QueuedConnection);
      },
      [this](LoadOutcome outcome)
      {
        // Qt 5 copies the functor it queues: the outcome travels in a shared_ptr.
        auto shared = std::make_shared<LoadOutcome>(std::move(outcome));
        QMetaObject::invokeMethod(
          this,
          [this, shared]
          {
            outcome_ = std::move(*shared);
            busy_ = false;
            emit finished();
          },
          Qt::QueuedConnection);
      }))
  {
    return false;
  }
  busy_ = true;
  return true;
}
} // namespace follicle::gui
