#pragma once
// The undo command for recipes run from a file (issue 3, item 6). Apply,
// delete and rename live beside the Workbench that issues them.
#include <QString>
#include <QUndoCommand>
#include <vector>

#include "app/gui/workbench.h"

namespace wb {

// A recipe's chain: one layer per step, added and removed together (the
// operator ran one recipe, so one Ctrl+Z takes it back).
class AddLayersCommand : public QUndoCommand {
 public:
  AddLayersCommand(Workbench* bench, std::vector<Layer> layers, int at, const QString& recipeName);
  void redo() override;
  void undo() override;

 private:
  Workbench* bench_;
  std::vector<Layer> layers_;
  int at_;
};

}  // namespace wb
