#pragma once
/**
 * @file EditCommand.h
 * @brief One stroke or strand edit on the undo stack.
 */
#include "StylingSession.h"

#include <QUndoCommand>

#include <functional>

namespace follicle::gui
{
/**
 * @class EditCommand
 * @brief Undoes and redoes a SessionEdit (a stroke, a strand, a change of the style's
 * parameters); the first redo() (when pushed) does nothing, since the edit is already on the
 * model. @p applied tells the window what was regrown (tiles, or all of it for parameters).
 */
class EditCommand : public QUndoCommand
{
public:
  using Applied = std::function<void(const EditResult& result)>;
  EditCommand(StylingSession& session, SessionEdit edit, Applied applied)
    : QUndoCommand(QString::fromStdString(edit.label))
    , session_(session)
    , edit_(std::move(edit))
    , applied_(std::move(applied))
  {
  }
  void undo() override { applied_(session_.apply(edit_, true)); }
  void redo() override
  {
    if (first_)
    {
      first_ = false;
      return;
    }
    applied_(session_.apply(edit_, false));
  }

private:
  StylingSession& session_;
  SessionEdit edit_;
  Applied applied_;
  bool first_ = true;
};
} // namespace follicle::gui
