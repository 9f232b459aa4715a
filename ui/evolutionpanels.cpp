#include "ui/evolutionpanels.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/motion/bodyparts.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace evo {

namespace {

QDoubleSpinBox* probabilityBox(QWidget* parent, const QString& tip)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(0.0, 1.0);
    box->setSingleStep(0.05);
    box->setDecimals(2);
    box->setToolTip(tip);
    return box;
}

// Tolerances in physical units (cm, cm³, cm/s of what a child adds over the input), shown
// with their unit.
QDoubleSpinBox* toleranceBox(QWidget* parent, const QString& unit, const QString& tip)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setSuffix(QLatin1Char(' ') + unit);
    box->setRange(0.0, 1e12);
    box->setDecimals(3);
    box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    box->setToolTip(tip);
    return box;
}

void setQuietly(QDoubleSpinBox* box, double value)
{
    const QSignalBlocker blocker(box);
    box->setValue(std::isfinite(value) ? value : box->maximum());
}

} // namespace

GaPanel::GaPanel(QWidget* parent) : QWidget(parent)
{
    mSize = new QSpinBox(this);
    mSize->setRange(1, 100);
    mSize->setToolTip(tr("How many individuals each generation has (25 is a 5 × 5 grid)"));
    mCrossover = probabilityBox(this, tr("The chance to switch parents at each gene when two or more parents mate"));
    mMutation = probabilityBox(this, tr("The chance that a gene mutates"));
    mAmount = probabilityBox(this, tr("How far a mutation moves a gene, as a fraction of its range"));
    mElitism = new QCheckBox(tr("Keep the selected parents"), this);
    mElitism->setToolTip(tr("Elitism: the selected individuals are carried over unchanged"));
    mFrozen = new QLabel(this);
    mFrozen->setWordWrap(true);
    mThawAll = new QPushButton(tr("Mutate every joint"), this);
    mThawAll->setToolTip(tr("Switch mutation back on for every joint"));
    auto* preset = new QPushButton(tr("Seed 3 preset"), this);
    preset->setToolTip(tr("A population of 5: select one to mutate or two to mate"));

    auto* form = new QFormLayout;
    form->addRow(tr("Population"), mSize);
    form->addRow(tr("Crossover"), mCrossover);
    form->addRow(tr("Mutation"), mMutation);
    form->addRow(tr("Amount"), mAmount);
    form->addRow(QString(), mElitism);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(mFrozen);
    layout->addWidget(mThawAll);
    layout->addWidget(preset);
    layout->addStretch(1);

    connect(mSize, &QSpinBox::valueChanged, this, [this] { read(0); });
    connect(mCrossover, &QDoubleSpinBox::valueChanged, this, [this] { read(1); });
    connect(mMutation, &QDoubleSpinBox::valueChanged, this, [this] { read(2); });
    connect(mAmount, &QDoubleSpinBox::valueChanged, this, [this] { read(3); });
    connect(mElitism, &QCheckBox::toggled, this, [this] { read(4); });
    connect(mThawAll, &QPushButton::clicked, this, [this] {
        mSettings.frozenJoints.clear();
        setSettings(mSettings);
        emit edited(5);
    });
    connect(preset, &QPushButton::clicked, this, [this] {
        GaSettings preset = GaSettings::seed3Preset();
        preset.frozenJoints = mSettings.frozenJoints;
        setSettings(preset);
        emit edited(6);
    });
    setSettings(mSettings);
}

void GaPanel::setSettings(const GaSettings& settings)
{
    mSettings = settings;
    const QSignalBlocker b0(mSize), b1(mElitism);
    mSize->setValue(settings.populationSize);
    setQuietly(mCrossover, settings.crossoverProbability);
    setQuietly(mMutation, settings.mutationProbability);
    setQuietly(mAmount, settings.mutationAmount);
    mElitism->setChecked(settings.elitism);
    mFrozen->setText(settings.frozenJoints.isEmpty()
                         ? tr("Every joint mutates. Shift+click a joint on a character to switch its mutation off.")
                         : tr("Mutation off for: %1").arg(settings.frozenJoints.join(QStringLiteral(", "))));
    mThawAll->setEnabled(!settings.frozenJoints.isEmpty());
}

void GaPanel::read(int field)
{
    mSettings.populationSize = mSize->value();
    mSettings.crossoverProbability = mCrossover->value();
    mSettings.mutationProbability = mMutation->value();
    mSettings.mutationAmount = mAmount->value();
    mSettings.elitism = mElitism->isChecked();
    emit edited(field);
}

FilterPanel::FilterPanel(QWidget* parent) : QWidget(parent)
{
    auto group = [this](const QString& title, const QString& tip) {
        auto* box = new QGroupBox(title, this);
        box->setCheckable(true);
        box->setToolTip(tip);
        return box;
    };
    const auto label = [this](FilterId id) { return tr(filterDescriptor(id).label); };
    mBalance = group(label(FilterId::Balance), tr("Zero moment point against the support polygon (seed 1 §4.2)"));
    const auto unit = [](FilterId id) { return QString::fromUtf8(filterDescriptor(id).unit); };
    mBalanceTolerance = toleranceBox(mBalance, unit(FilterId::Balance), tr("Largest accepted distance of the ZMP outside the support "
                                                            "polygon beyond the input's own, in the worst tenth of the frames (90th percentile)"));
    mSupportScale = new QDoubleSpinBox(mBalance);
    mSupportScale->setRange(0.1, 10.0);
    mSupportScale->setSingleStep(0.1);
    mSupportScale->setToolTip(tr("K: the support polygon is scaled by K about its centroid (larger is more lenient)"));
    auto* balance = new QFormLayout(mBalance);
    balance->addRow(tr("Tolerance"), mBalanceTolerance);
    balance->addRow(tr("Support K"), mSupportScale);

    mCollision = group(label(FilterId::Collision), tr("Bones that pass through each other (seed 1 §4.3)"));
    mCollisionTolerance = toleranceBox(mCollision, unit(FilterId::Collision), tr("Largest accepted overlap of the bones' boxes beyond the "
                                                                 "input's own (per bone pair and frame), in the worst tenth of "
                                                                 "the frames (90th percentile)"));
    (new QFormLayout(mCollision))->addRow(tr("Tolerance"), mCollisionTolerance);

    mSkate = group(label(FilterId::Skate), tr("Planted feet that slide over the ground"));
    mSkateTolerance = toleranceBox(mSkate, unit(FilterId::Skate), tr("Largest accepted sliding of planted feet beyond the input's "
                                                          "own, per second of clip"));
    (new QFormLayout(mSkate))->addRow(tr("Tolerance"), mSkateTolerance);

    mDispersion = group(tr("Dispersion"), tr("Spread the children apart so they do not look alike (seed 1 §4.5)"));
    mLevel = probabilityBox(mDispersion, tr("How hard to spread: the share of extra candidates bred per individual"));
    const QString names[3] = {tr("Trunk and head"), tr("Arms"), tr("Legs")};
    auto* parts = new QVBoxLayout;
    for (int i = 0; i < 3; ++i) {
        mParts[i] = new QCheckBox(names[i], mDispersion);
        mParts[i]->setToolTip(tr("Compare these body parts when judging how alike two motions look"));
        parts->addWidget(mParts[i]);
    }
    auto* dispersion = new QFormLayout(mDispersion);
    dispersion->addRow(tr("Level"), mLevel);
    dispersion->addRow(tr("Compare"), parts);

    mTries = new QSpinBox(this);
    mTries->setRange(1, 100);
    mTries->setToolTip(tr("How many times a child that fails a filter is bred again before the best one is kept"));
    auto* tries = new QFormLayout;
    tries->addRow(tr("Replacement tries"), mTries);
    auto* hint = new QLabel(tr("Seed 1's advice: filters early, dispersion late."), this);
    hint->setWordWrap(true);
    auto* defaults = new QPushButton(tr("Defaults for this clip"), this);

    auto* layout = new QVBoxLayout(this);
    for (QWidget* w : std::initializer_list<QWidget*>{mBalance, mCollision, mSkate, mDispersion})
        layout->addWidget(w);
    layout->addLayout(tries);
    layout->addWidget(hint);
    layout->addWidget(defaults);
    layout->addStretch(1);

    int field = 0;
    for (QGroupBox* box : {mBalance, mCollision, mSkate, mDispersion})
        connect(box, &QGroupBox::toggled, this, [this, f = field++] { read(f); });
    for (QDoubleSpinBox* box : {mBalanceTolerance, mSupportScale, mCollisionTolerance, mSkateTolerance, mLevel})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, f = field++] { read(f); });
    for (QCheckBox* box : mParts)
        connect(box, &QCheckBox::toggled, this, [this, f = field++] { read(f); });
    connect(mTries, &QSpinBox::valueChanged, this, [this, f = field++] { read(f); });
    connect(defaults, &QPushButton::clicked, this, [this, f = field++] {
        mSettings = mDefaults;
        show(mSettings);
        emit edited(f);
    });
}

void FilterPanel::setSettings(const FilterSettings& settings, const FilterSettings& defaults, const Clip& input)
{
    mSettings = settings;
    mDefaults = defaults;
    for (auto& joints : mPartJoints)
        joints.clear();
    // Dispersion's body parts (trunk, arms, legs) by the body's shape, not its joint names.
    const std::vector<JointPart> parts = bodyParts(input.skeleton, findBodyRoles(input));
    for (int j = 0; j < int(parts.size()); ++j) {
        switch (parts[size_t(j)].part) {
        case BodyPart::UpperArm: case BodyPart::ForeArm: case BodyPart::Hand:
            mPartJoints[1].push_back(j);
            break;
        case BodyPart::Thigh: case BodyPart::Shank: case BodyPart::Foot: case BodyPart::Toe:
            mPartJoints[2].push_back(j);
            break;
        default:
            mPartJoints[0].push_back(j);
        }
    }
    show(settings);
}

void FilterPanel::show(const FilterSettings& s)
{
    const QSignalBlocker b0(mBalance), b1(mCollision), b2(mSkate), b3(mDispersion), b4(mTries);
    mBalance->setChecked(s.balance.enabled);
    setQuietly(mBalanceTolerance, s.balance.tolerance);
    setQuietly(mSupportScale, s.balance.supportScale);
    mCollision->setChecked(s.collision.enabled);
    setQuietly(mCollisionTolerance, s.collision.tolerance);
    mSkate->setChecked(s.skate.enabled);
    setQuietly(mSkateTolerance, s.skate.tolerance);
    mDispersion->setChecked(s.dispersion.enabled);
    setQuietly(mLevel, s.dispersion.level);
    const std::vector<int>& used = s.dispersion.joints;
    for (int i = 0; i < 3; ++i) {
        const QSignalBlocker blocker(mParts[i]);
        const bool all = used.empty();
        const bool any = std::any_of(mPartJoints[i].begin(), mPartJoints[i].end(),
                                     [&](int j) { return std::find(used.begin(), used.end(), j) != used.end(); });
        mParts[i]->setChecked(all || any);
        mParts[i]->setEnabled(!mPartJoints[i].empty());
    }
    mTries->setValue(s.maxTries);
}

void FilterPanel::read(int field)
{
    mSettings.balance.enabled = mBalance->isChecked();
    mSettings.balance.tolerance = mBalanceTolerance->value();
    mSettings.balance.supportScale = mSupportScale->value();
    mSettings.collision.enabled = mCollision->isChecked();
    mSettings.collision.tolerance = mCollisionTolerance->value();
    mSettings.skate.enabled = mSkate->isChecked();
    mSettings.skate.tolerance = mSkateTolerance->value();
    mSettings.dispersion.enabled = mDispersion->isChecked();
    mSettings.dispersion.level = mLevel->value();
    std::vector<int> joints;
    bool all = true;
    for (int i = 0; i < 3; ++i) {
        if (mParts[i]->isChecked())
            joints.insert(joints.end(), mPartJoints[i].begin(), mPartJoints[i].end());
        else if (!mPartJoints[i].empty())
            all = false;
    }
    if (joints.empty() && !all) {
        show(mSettings); // comparing no body part is refused: the last box stays checked
        return;
    }
    if (all)
        joints.clear(); // every joint
    std::sort(joints.begin(), joints.end());
    mSettings.dispersion.joints = joints;
    mSettings.maxTries = mTries->value();
    emit edited(field);
}

} // namespace evo
