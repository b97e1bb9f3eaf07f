#pragma once
// The words of a grade (weld_standards.h) that the GUI shows in the UI
// language: the verdicts, the reason of a level that passes, and the names of
// the imperfections in resources/standards/*.json (ISO 5817, AWS D1.1).
// QT_TRANSLATE_NOOP marks them for lupdate without Qt; the grade's JSON keeps
// the English (the CLI's and the machine-readable reports' language), and the
// inspection page translates with QCoreApplication::translate(kStandardScope, ...).
#include "algorithms/core/params.h"  // QT_TRANSLATE_NOOP without Qt

namespace wb {

inline constexpr const char* kStandardScope = "wb::WeldStandards";

// The reason of a level or slice that passes every check.
inline constexpr const char* kEveryCheckWithinLimits =
    QT_TRANSLATE_NOOP("wb::WeldStandards", "every check within its limits");

// Verdicts, check statuses and level names as the grade writes them.
inline constexpr const char* kStandardWords[] = {
    QT_TRANSLATE_NOOP("wb::WeldStandards", "pass"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "fail"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "not graded"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "not measured"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "not checked"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "unlimited"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "statically loaded"),
};

// The imperfection names of the tables in resources/standards/ (a name not
// listed here is shown as the table spells it).
inline constexpr const char* kImperfectionNames[] = {
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Excessive convexity"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Excessive throat thickness"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Throat thickness too small"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Excessive asymmetry of fillet weld (unequal legs)"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Incorrect weld toe"),
    QT_TRANSLATE_NOOP("wb::WeldStandards", "Undersized fillet weld (smaller leg under the nominal size)"),
};

}  // namespace wb
