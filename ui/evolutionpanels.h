#pragma once

#include "libevo/evolve/evaluation.h"
#include "libevo/evolve/reproduction.h"

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace evo {

// The GA settings (seed 1 §3) as a form: population size, crossover and mutation
// probabilities and mutation amount (shown as percentages), elitism, and the joints whose
// mutation is switched off. setSettings() shows a value without emitting; every change by the
// user emits edited() with a field id (to merge a spin box's steps into one undo step) after
// settings() has the value. The window's keys (N, Space, undo and redo) keep working while a
// field has focus (FieldKeys); Enter in a field emits editingDone() (for the owner to give
// focus back to the grid).
class GaPanel : public QWidget {
    Q_OBJECT
public:
    explicit GaPanel(QWidget* parent = nullptr);
    void setSettings(const GaSettings& settings);
    GaSettings settings() const { return mSettings; }

signals:
    void edited(int field);
    void editingDone();

private:
    void read(int field);

    GaSettings mSettings;
    QSpinBox* mSize;
    QDoubleSpinBox* mCrossover;
    QDoubleSpinBox* mMutation;
    QDoubleSpinBox* mAmount;
    QCheckBox* mElitism;
    QLabel* mFrozen;
    QPushButton* mThawAll;
};

// The filters (seed 1 §4): balance, self-collision, foot skate and dispersion, each on/off
// with its tolerance, and the replacement tries, over the settings of one clip (thresholds
// are in the clip's file units; the defaults come from FilterSettings::defaults).
// `Defaults` puts back the clip's defaults. Tolerances show rounded to three significant
// digits with their unit. Same signalling and keys as GaPanel.
class FilterPanel : public QWidget {
    Q_OBJECT
public:
    explicit FilterPanel(QWidget* parent = nullptr);
    // `defaults` is what the Defaults button restores; the body parts dispersion may compare
    // are those of `input`'s body roles (found by shape).
    void setSettings(const FilterSettings& settings, const FilterSettings& defaults, const Clip& input);
    FilterSettings settings() const { return mSettings; }

signals:
    void edited(int field);
    void editingDone();

private:
    void read(int field);
    void show(const FilterSettings& settings);

    FilterSettings mSettings;
    FilterSettings mDefaults;
    std::vector<int> mPartJoints[3]; // trunk and head, arms, legs
    QGroupBox* mBalance;
    QDoubleSpinBox* mBalanceTolerance;
    QDoubleSpinBox* mSupportScale;
    QGroupBox* mCollision;
    QDoubleSpinBox* mCollisionTolerance;
    QGroupBox* mSkate;
    QDoubleSpinBox* mSkateTolerance;
    QGroupBox* mDispersion;
    QDoubleSpinBox* mLevel;
    QCheckBox* mParts[3];
    QSpinBox* mTries;
    QCheckBox* mFootLock; // FilterSettings::footLock
};

} // namespace evo
