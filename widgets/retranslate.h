#pragma once
// Re-translating texts that a widget set once, in its constructor, with tr().
//
// A TextRecorder is installed once, above every other translator: it passes
// each lookup on to the current language's translator and remembers which
// (context, source) each text it handed out came from. retranslateTexts()
// then finds the source of a label's, a button's or a group box's current
// text and sets it in the language now in force, so that a tool page open
// while the language changes follows it (issue 21 item 2) without a
// retranslateUi() that repeats every tr() of its constructor. Texts made with
// arg() or from results are not found and stay as they are: the page writes
// those again when it shows its next result.
#include <QString>

class QTranslator;
class QWidget;

namespace wb {

// Makes `translator` (owned from now on; nullptr for English) the current
// language's. Installs the recorder on first use.
void setLanguageTranslator(QTranslator* translator);

// `text`, a tr() result in any language used so far, in the current
// language; `text` itself when it never came from tr().
// `found` (if given) says whether `text` came from tr().
QString retranslated(const QString& text, bool* found = nullptr);

// Every static text under `root` (its window title, labels, buttons, check
// boxes, group box titles, tab titles, tool tips and placeholders, and combo
// box items) that came from tr(), in the current language.
void retranslateTexts(QWidget* root);

}  // namespace wb
