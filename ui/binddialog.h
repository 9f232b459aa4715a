#pragma once

#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace evo {

// Bind Gene: the attribute (fixed when a control point was clicked, else chosen among the
// unbound attributes of any deformer), the gene's name and range in the unit a designer reads
// (suggestGene: degrees, frames or %), and "Mirror on …" — one gene driving the same point on
// the other side of the body, mirrored — offered when that side has a matching deformer, else
// greyed with the reason as its tooltip.
class BindDialog : public QDialog {
    Q_OBJECT
public:
    // `attribute` empty: the dialog lists the deformers and their unbound attributes.
    BindDialog(const SearchSpace& space, const Clip& clip, int deformer, const QString& attribute, QWidget* parent = nullptr);

    // The gene as the fields say (with its mirror link when ticked); invalid until an
    // attribute is chosen whose gene can be made (see error()).
    std::optional<Gene> gene() const;
    QString error() const { return mError; }

    QComboBox* deformerBox() const { return mDeformer; }
    QComboBox* attributeBox() const { return mAttribute; }
    QCheckBox* mirrorBox() const { return mMirror; }
    QDoubleSpinBox* minimumBox() const { return mMinimum; }
    QDoubleSpinBox* maximumBox() const { return mMaximum; }

private:
    void fillAttributes();
    void suggest();

    const SearchSpace& mSpace;
    const Clip& mClip;
    QComboBox* mDeformer;
    QComboBox* mAttribute;
    QLineEdit* mName;
    QDoubleSpinBox* mMinimum;
    QDoubleSpinBox* mMaximum;
    QLabel* mMeaning;
    QCheckBox* mMirror;
    std::optional<Gene> mSuggested;
    QString mError;
};

} // namespace evo
