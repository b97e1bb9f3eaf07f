// Every label the GUI shows for a declaration (issue 21 item 10): stage
// titles, parameter labels and the labels of choices (a choice without one
// shows its value) name the method, never a paper ("paper", "seed 003"); the
// citation belongs in the help text. The keys and choice values ("paper",
// "paper003") stay: recipes, the CLI and JSON use them.
#include <QRegularExpression>
#include <QString>
#include <QtTest>

#include "algorithms/core/params.h"
#include "algorithms/export/exporter.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/weld_standards.h"
#include "algorithms/planning/fillet_seam_planner.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/saddle_planner.h"
#include "algorithms/planning/seam_matcher.h"
#include "algorithms/planning/seam_model_library.h"
#include "algorithms/planning/trajectory/bspline.h"
#include "algorithms/planning/vgroove_planner.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/seam_lift.h"
#include "algorithms/vision/stereo_seam.h"
#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/vision/weld_skeleton.h"
#include "calibration/ucs/ucs_calibration.h"

class LabelsTest : public QObject {
  Q_OBJECT

 private slots:
  void noLabelNamesAPaper() {
    std::vector<const wb::StageDecl*> decls = {&wb::seamModelFromPlanDecl(),
                                               &wb::saddlePlannerDecl(),
                                               &wb::meshPlannerDecl(),
                                               &wb::traj::bsplineFitDecl(),
                                               &wb::filletSeamDecl(),
                                               &wb::seamMatcherDecl(),
                                               &wb::vgroovePlannerDecl(),
                                               &wb::gradingDecl(),
                                               &wb::tjointDecl(),
                                               &wb::tjointPaperDecl(),
                                               &wb::exportOptionsDecl(),
                                               &wb::vision::weldSegmenterDecl(),
                                               &wb::vision::monoSeamDecl(),
                                               &wb::vision::stereoSeamDecl(),
                                               &wb::vision::weldSkeletonDecl(),
                                               &wb::frameRenderDecl(),
                                               &wb::ucs::ucsDecl()};
    for (const wb::Stage* stage : wb::builtinStages().all()) decls.push_back(&stage->decl());
    const QRegularExpression paper(QStringLiteral("paper|seed 0"), QRegularExpression::CaseInsensitiveOption);
    QStringList found;
    int labels = 0;
    auto check = [&](const wb::StageDecl& d, const std::string& what, const char* text) {
      ++labels;
      const QString t = QString::fromUtf8(text ? text : "");
      if (t.contains(paper)) found << QString::fromStdString(d.type + " " + what + ": ") + t;
    };
    for (const wb::StageDecl* d : decls) {
      check(*d, "title", d->label);
      for (const wb::ParamDecl& p : d->params) {
        check(*d, p.key, p.label);
        if (p.type != wb::ParamType::Choice) continue;
        for (std::size_t i = 0; i < p.choices.size(); ++i)
          check(*d, p.key + "=" + p.choices[i], i < p.choice_labels.size() ? p.choice_labels[i] : p.choices[i].c_str());
      }
    }
    QVERIFY(labels > 200);
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QStringLiteral("\n"))));
  }
};

QTEST_MAIN(LabelsTest)
#include "test_labels.moc"
