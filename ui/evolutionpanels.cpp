#include "ui/evolutionpanels.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/motion/bodyparts.h"
#include "ui/fieldkeys.h"
#include "ui/figures.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

// A double spin box that shows its value rounded for reading (roundedFigure) while keeping
// the exact value until the designer types another.
class FigureBox : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;
    QString textFromValue(double value) const override { return roundedFigure(value); }
};

// A probability (a fraction in [0, 1] in the settings) shown and typed as a percentage.
class PercentBox : public QDoubleSpinBox {
public:
    explicit PercentBox(QWidget* parent) : QDoubleSpinBox(parent)
    {
        setRange(0.0, 100.0);
        setSingleStep(5.0);
        setDecimals(1);
        setSuffix(QStringLiteral(" %"));
    }
    QString textFromValue(double value) const override { return roundedFigure(value); }
};

PercentBox* percentBox(QWidget* parent, const QString& tip)
{
    auto* box = new PercentBox(parent);
    box->setToolTip(tip);
    return box;
}

// Tolerances in physical units (cm, cm³, cm/s of what a child adds over the input), shown
// with their unit, rounded for reading.
QDoubleSpinBox* toleranceBox(QWidget* parent, const QString& unit, const QString& tip)
{
    auto* box = new FigureBox(parent);
    box->setSuffix(QLatin1Char(' ') + unit);
    box->setRange(0.0, 1e12);
    box->setDecimals(4);
    box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    box->setToolTip(tip);
    return box;
}

void setQuietly(QDoubleSpinBox* box, double value)
{
    const QSignalBlocker blocker(box);
    box->setValue(std::isfinite(value) ? value : box->maximum());
}

// FilterPanel's field ids (edited()): the four groups, then the spin boxes in the order they
// are connected; the dispersion level is the fifth spin box.
constexpr int kLevelField = 8;

} // namespace

GaPanel::GaPanel(QWidget* parent) : QWidget(parent)
{
    mSize = new QSpinBox(this);
    mSize->setRange(1, 100);
    mSize->setSuffix(tr(" characters"));
    mSize->setToolTip(tr("How many characters each new generation has: 25 fill a 5 × 5 grid, 5 are quick to judge"));
    mCrossover = percentBox(this, tr("When two or more characters are selected: how often a child switches from one parent's "
                                     "values to another's. Higher mixes the parents more finely."));
    mMutation = percentBox(this, tr("How many of a child's values are changed at random. Higher brings more surprises, "
                                    "lower keeps children close to their parents."));
    mAmount = percentBox(this, tr("How far a random change goes, as a share of the value's whole range. Lower for fine "
                                  "tuning, higher to explore."));
    mElitism = new QCheckBox(tr("Keep the selected parents"), this);
    mElitism->setToolTip(tr("The characters you select come back unchanged in the next generation, beside their children"));
    mFrozen = new QLabel(this);
    mFrozen->setWordWrap(true);
    mFrozen->setToolTip(tr("Joints whose motion stays as it is in every child"));
    mThawAll = new QPushButton(tr("Mutate every joint"), this);
    mThawAll->setToolTip(tr("Let every joint change again in the next children"));
    auto* preset = new QPushButton(tr("Five at a time"), this);
    preset->setToolTip(tr("Generations of 5 characters: select one to vary it, or two to mix them"));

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
    connect(FieldKeys::install(this), &FieldKeys::editingDone, this, &GaPanel::editingDone);
    setSettings(mSettings);
}

void GaPanel::setSettings(const GaSettings& settings)
{
    mSettings = settings;
    const QSignalBlocker b0(mSize), b1(mElitism);
    mSize->setValue(settings.populationSize);
    setQuietly(mCrossover, settings.crossoverProbability * 100.0);
    setQuietly(mMutation, settings.mutationProbability * 100.0);
    setQuietly(mAmount, settings.mutationAmount * 100.0);
    mElitism->setChecked(settings.elitism);
    mFrozen->setText(settings.frozenJoints.isEmpty()
                         ? tr("Every joint mutates. Shift+click a joint on a character to switch its mutation off.")
                         : tr("Mutation off for: %1").arg(settings.frozenJoints.join(QStringLiteral(", "))));
    mThawAll->setEnabled(!settings.frozenJoints.isEmpty());
}

void GaPanel::read(int field)
{
    // Only the field that changed: the others keep their exact values (a percentage on screen
    // is rounded).
    switch (field) {
    case 0: mSettings.populationSize = mSize->value(); break;
    case 1: mSettings.crossoverProbability = mCrossover->value() / 100.0; break;
    case 2: mSettings.mutationProbability = mMutation->value() / 100.0; break;
    case 3: mSettings.mutationAmount = mAmount->value() / 100.0; break;
    case 4: mSettings.elitism = mElitism->isChecked(); break;
    default: break;
    }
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
    const auto label = [](FilterId id) { return tr(filterDescriptor(id).label); };
    const auto unit = [](FilterId id) { return QString::fromUtf8(filterDescriptor(id).unit); };
    mBalance = group(label(FilterId::Balance), tr("Breed again any child that would fall over: its weight must stay over its feet "
                                                  "about as well as in the input clip"));
    mBalanceTolerance = toleranceBox(mBalance, unit(FilterId::Balance),
                                     tr("How far outside its feet a child may lean beyond what the input clip does, in its "
                                        "worst moments (the worst tenth of the frames). Larger lets more through."));
    mSupportScale = new FigureBox(mBalance);
    mSupportScale->setRange(0.1, 10.0);
    mSupportScale->setSingleStep(0.1);
    mSupportScale->setSuffix(tr(" × feet"));
    mSupportScale->setToolTip(tr("How large the area under the feet counts: 1 is the feet themselves, 2 twice their size "
                                 "(more lenient)"));
    auto* balance = new QFormLayout(mBalance);
    balance->addRow(tr("Tolerance"), mBalanceTolerance);
    balance->addRow(tr("Support area"), mSupportScale);

    mCollision = group(label(FilterId::Collision), tr("Breed again any child whose limbs pass through each other or through "
                                                      "the body more than in the input clip"));
    mCollisionTolerance = toleranceBox(mCollision, unit(FilterId::Collision),
                                       tr("How much two body parts may overlap beyond what the input clip does, in the worst "
                                          "tenth of the frames. Larger lets more through."));
    (new QFormLayout(mCollision))->addRow(tr("Tolerance"), mCollisionTolerance);

    mSkate = group(label(FilterId::Skate), tr("Breed again any child whose planted feet slide over the ground more than in "
                                              "the input clip"));
    mSkateTolerance = toleranceBox(mSkate, unit(FilterId::Skate),
                                   tr("How fast a planted foot may slide beyond what the input clip does, averaged over the "
                                      "clip. Larger lets more through."));
    (new QFormLayout(mSkate))->addRow(tr("Tolerance"), mSkateTolerance);

    mDispersion = group(tr("Dispersion"), tr("Breed extra children and keep those least alike, so the grid shows more "
                                             "different motions"));
    mLevel = percentBox(mDispersion, tr("How hard to spread the children apart: extra children bred per place, as a share "
                                        "(100 % breeds twice as many to choose from)"));
    const QString names[3] = {tr("Trunk and head"), tr("Arms"), tr("Legs")};
    auto* parts = new QVBoxLayout;
    for (int i = 0; i < 3; ++i) {
        mParts[i] = new QCheckBox(names[i], mDispersion);
        mParts[i]->setToolTip(tr("Look at these body parts when judging how alike two motions are"));
        parts->addWidget(mParts[i]);
    }
    auto* dispersion = new QFormLayout(mDispersion);
    dispersion->addRow(tr("Level"), mLevel);
    dispersion->addRow(tr("Compare"), parts);

    mTries = new QSpinBox(this);
    mTries->setRange(1, 100);
    mTries->setSuffix(tr(" tries"));
    mTries->setToolTip(tr("How many times a child that fails a filter is bred again; after the last try the least bad "
                          "one is kept and marked as best effort"));
    auto* tries = new QFormLayout;
    tries->addRow(tr("Breed again up to"), mTries);
    mFootLock = new QCheckBox(tr("Plant the feet before judging"), this);
    mFootLock->setToolTip(tr("On by default: over the input's ground contacts each child's feet (ankles and toes) move as "
                             "the input's do, where the child put them (the legs bent to reach, never stretched past the "
                             "input's reach), before the filters judge it; what you see and export is that motion. Projects "
                             "saved before this setting keep it off"));
    tries->addRow(QString(), mFootLock);
    auto* hint = new QLabel(tr("Tip: keep the filters on from the start; switch dispersion on later, once the characters "
                               "move roughly as you want."), this);
    hint->setWordWrap(true);
    auto* defaults = new QPushButton(tr("Defaults for this clip"), this);
    defaults->setToolTip(tr("Put back the tolerances measured for this clip, with balance and collision on"));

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
    connect(mFootLock, &QCheckBox::toggled, this, [this, f = field++] { read(f); });
    connect(FieldKeys::install(this), &FieldKeys::editingDone, this, &FilterPanel::editingDone);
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
    const QSignalBlocker b0(mBalance), b1(mCollision), b2(mSkate), b3(mDispersion), b4(mTries), b5(mFootLock);
    mFootLock->setChecked(s.footLock);
    mBalance->setChecked(s.balance.enabled);
    setQuietly(mBalanceTolerance, s.balance.tolerance);
    setQuietly(mSupportScale, s.balance.supportScale);
    mCollision->setChecked(s.collision.enabled);
    setQuietly(mCollisionTolerance, s.collision.tolerance);
    mSkate->setChecked(s.skate.enabled);
    setQuietly(mSkateTolerance, s.skate.tolerance);
    mDispersion->setChecked(s.dispersion.enabled);
    setQuietly(mLevel, s.dispersion.level * 100.0);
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
    mSettings.footLock = mFootLock->isChecked();
    mSettings.dispersion.enabled = mDispersion->isChecked();
    if (field == kLevelField) // the others keep their exact value (it shows rounded)
        mSettings.dispersion.level = mLevel->value() / 100.0;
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
