#pragma once
// The operator workbench (issue 3): a dock listing the registered stages with
// their generated panels, a live preview that re-runs the chosen stage on a
// worker thread and only recolours the points in the CloudView, the
// histogram with draggable limits, and "Apply" into a list of layers whose
// applied stages form a recipe. Every apply and delete is a QUndoCommand.
#include <QColor>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "algorithms/core/stage.h"
#include "algorithms/recipe/recipe.h"
#include "app/gui/document.h"
#include "widgets/job_runner.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedLayout;
class QUndoStack;

namespace wb {

class CloudView;
class ClusterTable;
class ColourBar;
class CropBoxWidget;
class HistogramWidget;
class LayerTree;
class StagePanel;

class Workbench : public QWidget {
  Q_OBJECT

 public:
  // Debounce of the preview after the last change.
  static constexpr int kPreviewDelayMs = 150;
  // A preview running this long shows its progress bar and Cancel (a quicker
  // one would only flicker them); its old counts are greyed from the start.
  static constexpr int kBusyDelayMs = 250;

  // Edits the layers of `document` (which outlives it).
  Workbench(CloudView* view, QUndoStack* undo, Document* document, QWidget* parent = nullptr, bool persist = true);
  ~Workbench() override;

  // A newly loaded scan: one layer "Scan", the undo history cleared (called
  // when the document's scan changes).
  void setScan(CloudPtr cloud, const QString& name);

  // Chooses the stage by recipe type ("pass_through"); false when unknown.
  bool selectStage(const std::string& type);
  StagePanel* currentPanel() const;
  HistogramWidget* histogram() const { return histogram_; }
  ColourBar* colourBar() const { return colourBar_; }
  ClusterTable* clusterTable() const { return clusterTable_; }
  // The interactive box in the view, tied to the crop_box panel while that stage is chosen.
  CropBoxWidget* cropBoxWidget() const { return cropBox_; }
  // The overlay of the fitted model(s) in the view.
  static constexpr const char* kModelOverlay = "model";
  const Stage* currentStage() const;

  // Makes a layer from the current preview's kept points (an undoable command).
  // False, with the reason in the status line, when there is nothing to apply.
  // While the preview of the panel's values is still on its way (a field just
  // chosen, a value just typed), the request is kept and done when that preview
  // lands: the first click applies (issue 21 item 4), and false is returned now.
  bool apply();
  // An Apply is waiting for the preview (see apply()).
  bool applyPending() const { return applyRequest_.has_value(); }
  bool saveRecipeTo(const QString& path);  // the shown layer's recipe
  std::size_t shownRecipeStages() const;   // how many stages that recipe has (0: the scan as read)

  // Save layer as cloud (issue 21, item 7): layer `at`'s points with every
  // field the scan has (intensity, colour, normals), by the extension of
  // `path` (.pcd or .ply, both binary), written atomically through a job
  // (layerSaved or layerSaveFailed follow; a failure also shows a message
  // box naming the file). False, with nothing started, for a bad layer or
  // another save still running.
  bool saveLayerTo(int at, const QString& path);
  // The file dialog for it: in the scan's folder, "<scan>_<layer name>.pcd" proposed.
  void saveLayerDialog(int at);
  bool saveBusy() const { return saveJobs_.isBusy(); }

  const std::vector<Layer>& layers() const { return layers_; }
  int shownLayer() const { return shown_; }
  void addLayer(const Layer& layer, int at);  // used by the undo commands
  Layer removeLayer(int at);
  void renameLayer(int at, const QString& name);
  // Several layers at once (a recipe's chain), shown once at the end.
  void insertLayers(int at, const std::vector<Layer>& layers);
  void removeLayers(int at, int count);
  // A restored session: these layers, no undo history.
  void restoreLayers(std::vector<Layer> layers, int shown);
  // From the layer tree. Delete is an undoable command; visibility, colouring
  // and point size are view state and change no data.
  void deleteLayer(int at);
  void setLayerVisible(int at, bool visible);
  void setLayerColouring(int at, LayerColouring colouring);
  void setLayerColour(int at, const QColor& colour);
  void setLayerPointSize(int at, float pixels);
  // The layer clicked in the tree becomes the shown one (when visible).
  void selectLayer(int at);
  QUndoStack* undoStack() const { return undo_; }
  LayerTree* layerTree() const { return layerTree_; }

  // The last finished preview, for tests.
  bool previewBusy() const { return pending_ || previewJobs_.isBusy(); }
  // The stage's compute time of the last finished preview (ms), -1 before any.
  double lastPreviewMs() const;

 signals:
  void previewFinished();
  void layerSaved(const QString& path);
  void layerSaveFailed(const QString& path, const QString& message);
  // The shown layer changed (apply, undo, visibility, delete).
  void layerShown();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Outcome;
  void retranslate();
  void onParamsChanged();
  void schedulePreview();
  void startPreview();
  // For a preview_only result the job goes on making the points (previewBusy() stays true).
  void onPreviewDone(std::shared_ptr<Outcome> outcome);
  void showCounts(const Outcome& outcome);
  void cancelPreview();
  void previewEnded();      // the busy row goes, the counts are the shown preview's
  void applyIfRequested();  // a finished preview does the Apply clicked while it ran
  void onPointsMade(std::shared_ptr<Outcome> outcome, std::shared_ptr<StageResult> made, const QString& error);
  void updateHistogramValues();
  void showCropBox();
  void refreshLayerList();
  void showLayer(int index);
  // The data's range for a range stage's limits (of its field), the data's
  // box for a box stage, the declared inlier threshold: each unless the user
  // set it for this scan (issue 21 item 3). `rangeOnly`: a field change.
  // False when nothing changed.
  bool applyDataDefaults(StagePanel* panel, const Cloud& cloud, bool rangeOnly = false);
  void showBaseColours();                           // height or single colour of the shown layer, without a preview
  void showPreviewColours(const Outcome& outcome);  // its classes through their table, else the height colours
  void suggestThreshold();
  void highlightCluster(int id);
  void showModelDetails();
  CloudPtr workingCloud() const;

  CloudView* view_;
  QUndoStack* undo_;
  bool persist_;
  QComboBox* stageCombo_ = nullptr;
  QStackedLayout* panels_ = nullptr;  // the stage panels, one shown
  std::vector<StagePanel*> panelList_;
  HistogramWidget* histogram_ = nullptr;
  QCheckBox* showAllDistances_ = nullptr;  // the distance histogram's whole range instead of its band
  QPushButton* suggestButton_ = nullptr;
  QLabel* countsLabel_ = nullptr;
  ColourBar* colourBar_ = nullptr;
  QLabel* modelLabel_ = nullptr;
  ClusterTable* clusterTable_ = nullptr;
  QWidget* busyRow_ = nullptr;  // a running preview's progress bar and Cancel
  QProgressBar* busyBar_ = nullptr;
  QPushButton* cancelPreviewButton_ = nullptr;
  QTimer busyDelay_;
  QPushButton* applyButton_ = nullptr;
  QLabel* layersCaption_ = nullptr;
  LayerTree* layerTree_ = nullptr;
  CropBoxWidget* cropBox_ = nullptr;

  Document* document_;
  std::vector<Layer>& layers_;                                      // the document's
  int& shown_;                                                      // the document's shown layer
  std::shared_ptr<const std::vector<std::uint8_t>> heightColours_;  // of the shown layer

  QTimer debounce_;
  JobRunner previewJobs_;  // a newer preview supersedes the running one
  JobRunner saveJobs_;     // Save layer as cloud
  QString savingPath_;
  int generation_ = 0;
  bool pending_ = false;
  std::shared_ptr<Outcome> last_;  // the newest finished preview
  struct ApplyRequest {
    StagePanel* panel = nullptr;  // says "Applying as soon as the preview is ready"
    CloudPtr cloud;
    nlohmann::json params;
  };
  std::optional<ApplyRequest> applyRequest_;  // Apply clicked before the preview of these values was ready
  QString histogramField_;
};

}  // namespace wb
