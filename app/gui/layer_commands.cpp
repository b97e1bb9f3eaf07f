#include "app/gui/layer_commands.h"

#include <QCoreApplication>

namespace wb {

AddLayersCommand::AddLayersCommand(Workbench* bench, std::vector<Layer> layers, int at, const QString& recipeName)
    : bench_(bench), layers_(std::move(layers)), at_(at) {
  setText(QCoreApplication::translate("wb::LayerTree", "Run recipe %1").arg(recipeName));
}

void AddLayersCommand::redo() { bench_->insertLayers(at_, layers_); }

void AddLayersCommand::undo() { bench_->removeLayers(at_, int(layers_.size())); }

}  // namespace wb
