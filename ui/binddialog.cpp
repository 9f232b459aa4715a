#include "ui/binddialog.h"

#include "libevo/deform/binding.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace evo {

BindDialog::BindDialog(const SearchSpace& space, const Clip& clip, int deformer, const QString& attribute, QWidget* parent)
    : QDialog(parent), mSpace(space), mClip(clip)
{
    setWindowTitle(tr("Bind Gene"));
    mDeformer = new QComboBox(this);
    for (const Deformer& d : space.deformers)
        mDeformer->addItem(QStringLiteral("%1 (%2)").arg(deformerName(d), deformerKind(d)));
    mDeformer->setCurrentIndex(deformer);
    mAttribute = new QComboBox(this);
    mName = new QLineEdit(this);
    mMinimum = new QDoubleSpinBox(this);
    mMaximum = new QDoubleSpinBox(this);
    for (QDoubleSpinBox* box : {mMinimum, mMaximum}) {
        box->setRange(-1e6, 1e6);
        box->setDecimals(2);
    }
    mMeaning = new QLabel(this);
    mMeaning->setWordWrap(true);
    mMirror = new QCheckBox(this);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Deformer"), mDeformer);
    form->addRow(tr("Attribute"), mAttribute);
    form->addRow(tr("Gene name"), mName);
    form->addRow(tr("Minimum"), mMinimum);
    form->addRow(tr("Maximum"), mMaximum);
    form->addRow(QString(), mMeaning);
    form->addRow(QString(), mMirror);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    if (!attribute.isEmpty()) { // a clicked point: its deformer and attribute are given
        mDeformer->setEnabled(false);
        mAttribute->addItem(attribute);
        mAttribute->setEnabled(false);
    } else {
        fillAttributes();
    }
    connect(mDeformer, &QComboBox::currentIndexChanged, this, [this] {
        fillAttributes();
        suggest();
    });
    connect(mAttribute, &QComboBox::currentIndexChanged, this, &BindDialog::suggest);
    suggest();
    buttons->button(QDialogButtonBox::Ok)->setEnabled(mSuggested.has_value());
    connect(mAttribute, &QComboBox::currentIndexChanged, this, [this, buttons] { buttons->button(QDialogButtonBox::Ok)->setEnabled(mSuggested.has_value()); });
}

void BindDialog::fillAttributes()
{
    const QSignalBlocker blocker(mAttribute);
    mAttribute->clear();
    const int d = mDeformer->currentIndex();
    if (d < 0)
        return;
    for (const QString& a : attributeNames(mSpace.deformers[size_t(d)]))
        if (mSpace.findGene(d, a) < 0)
            mAttribute->addItem(a);
}

void BindDialog::suggest()
{
    mSuggested.reset();
    const int d = mDeformer->currentIndex();
    const QString attribute = mAttribute->currentText();
    auto made = d >= 0 && !attribute.isEmpty() ? suggestGene(mSpace, mClip, d, attribute)
                                               : Result<Gene>(Error{QString(), 0, tr("every attribute of this deformer is bound")});
    if (!made) {
        mError = made.error().message;
        mMeaning->setText(mError);
        mMirror->setEnabled(false);
        return;
    }
    mError.clear();
    mSuggested = made.value();
    const Gene& g = *mSuggested;
    mName->setText(g.name);
    const QString suffix = g.unit == QStringLiteral("°") || g.unit == QStringLiteral("%") ? g.unit : QLatin1Char(' ') + g.unit;
    for (QDoubleSpinBox* box : {mMinimum, mMaximum})
        box->setSuffix(suffix);
    mMinimum->setValue(g.minimum);
    mMaximum->setValue(g.maximum);
    if (g.unit == QStringLiteral("°"))
        mMeaning->setText(tr("In degrees the curve moves where this attribute pulls hardest; 0 is the curve as it is now."));
    else if (g.unit == QStringLiteral("frames"))
        mMeaning->setText(tr("In frames the column moves in time; %1 is where it is now.").arg(g.defaultValue));
    else if (attribute == QStringLiteral("tempo"))
        mMeaning->setText(tr("In percent of the clip's speed; 100 % plays it as it is."));
    else if (g.unit == QStringLiteral("%"))
        mMeaning->setText(tr("In percent of the curve's swing about its middle; 100 % keeps it."));
    else
        mMeaning->setText(tr("In the file's length units the curve moves where this attribute pulls hardest."));
    auto target = mirrorTarget(mSpace, mClip, g);
    if (target) {
        mMirror->setText(tr("Also drive %1 of %2, mirrored (one gene for both sides)")
                             .arg(target->attribute, deformerName(mSpace.deformers[size_t(target->deformer)])));
        mMirror->setToolTip(tr("The other side moves as this side's mirror image across the body's middle"));
        mMirror->setEnabled(true);
    } else {
        mMirror->setText(tr("Mirror on the other side"));
        mMirror->setToolTip(target.error().message);
        mMirror->setChecked(false);
        mMirror->setEnabled(false);
    }
}

std::optional<Gene> BindDialog::gene() const
{
    if (!mSuggested)
        return std::nullopt;
    Gene g = *mSuggested;
    g.name = mName->text().trimmed();
    g.minimum = mMinimum->value();
    g.maximum = mMaximum->value();
    if (mMirror->isEnabled() && mMirror->isChecked()) {
        auto mirrored = withMirror(mSpace, mClip, g);
        if (mirrored)
            g = mirrored.value();
    }
    return g;
}

} // namespace evo
