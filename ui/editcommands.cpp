// MainWindow's editing commands for the search space: add a lattice, a scale/offset or a
// blueprint genotype on the selected channels, bind a gene (a clicked point or any attribute,
// in the designer's units, optionally mirrored), pin a pose; make the clip a loop or mirror it
// (the clip and the space as one step). Each is one undo step of the
// document; what they propose (names, ranges, mirrors) comes from libevo/deform/binding.

#include "ui/mainwindow.h"

#include "libevo/deform/binding.h"
#include "libevo/deform/channelref.h"
#include "libevo/deform/genotypes.h"
#include "libevo/deform/loop.h"
#include "libevo/deform/starterspace.h"
#include "libevo/motion/mirror.h"

#include "ui/binddialog.h"
#include "ui/channeltree.h"
#include "ui/curveview.h"
#include "ui/document.h"
#include "ui/render/playback.h"
#include "ui/statusline.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <cmath>

namespace evo {

std::vector<int> MainWindow::selectedChannelsOrExplain(const QString& action)
{
    const std::vector<int> channels = mChannels->selectedChannels();
    if (channels.empty())
        showError(action, tr("Select one or more channels in the Channels panel first: the deformer works on them together."));
    return channels;
}

void MainWindow::addLattice()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add lattice"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    std::vector<int> joints;
    QStringList labels;
    for (int ch : channels) {
        const ChannelRef ref = channelRefAt(clip.skeleton, ch);
        joints.push_back(clip.skeleton.findJoint(ref.joint));
        labels << ref.label();
    }
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add Lattice"));
    auto* name = new QLineEdit(freeDeformerName(mDocument->space(), bodyPartName(clip, joints)), &dialog);
    auto* covers = new QLabel(labels.size() <= 4 ? labels.join(QStringLiteral(", "))
                                                 : tr("%1, … and %2 more").arg(labels.mid(0, 3).join(QStringLiteral(", "))).arg(labels.size() - 3),
                              &dialog);
    covers->setToolTip(labels.join(QLatin1Char('\n')));
    covers->setWordWrap(true);
    auto* start = new QSpinBox(&dialog);
    auto* end = new QSpinBox(&dialog);
    start->setRange(0, clip.motion.frameCount() - 2);
    end->setRange(1, clip.motion.frameCount() - 1);
    end->setValue(clip.motion.frameCount() - 1);
    auto* columns = new QSpinBox(&dialog);
    columns->setRange(3, 16);
    columns->setValue(5);
    auto* rows = new QSpinBox(&dialog);
    rows->setRange(2, 16);
    rows->setValue(3);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("Name"), name);
    form->addRow(tr("Channels (%1)").arg(labels.size()), covers);
    form->addRow(tr("First frame"), start);
    form->addRow(tr("Last frame"), end);
    form->addRow(tr("Columns (time)"), columns);
    form->addRow(tr("Rows (value)"), rows);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (end->value() <= start->value()) {
        showError(tr("Add lattice"), tr("The last frame must come after the first."));
        return;
    }
    const QString chosen = name->text().trimmed();
    if (chosen.isEmpty() || freeDeformerName(mDocument->space(), chosen) != chosen) {
        showError(tr("Add lattice"), tr("Give the lattice a name that no deformer has yet."));
        return;
    }
    std::vector<LatticeChannel> boxes;
    for (int ch : channels)
        boxes.push_back(latticeChannelFor(clip, ch));
    mDocument->addDeformer(LatticeDeformer::create(chosen, std::move(boxes), start->value(), end->value(), columns->value(), rows->value()),
                           tr("Add lattice %1 on %2 channel(s)").arg(chosen).arg(labels.size()));
    mStatus->setText(tr("Added lattice %1 on %2: drag its points, or click one and bind it (Ctrl+B)").arg(chosen, labels.join(QStringLiteral(", "))));
}

void MainWindow::addScaleOffset()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add scale/offset"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    std::vector<ChannelRef> refs;
    std::vector<int> joints;
    for (int ch : channels) {
        refs.push_back(channelRefAt(clip.skeleton, ch));
        joints.push_back(clip.skeleton.findJoint(refs.back().joint));
    }
    // Seed 3's genotype: an s gene (%) and an o gene (°) per channel, made at once.
    const QString name = freeDeformerName(mDocument->space(), tr("%1 scale/offset").arg(bodyPartName(clip, joints)));
    if (const int genes = addGenotype(tr("Add Scale/Offset"), name, addScaleOffsetGenotype(mDocument->space(), clip, refs, name)); genes > 0)
        mStatus->setText(tr("Added %1: %2 genes (scale in %, offset in °), at the end of the Genes table").arg(name).arg(genes));
}

void MainWindow::addDisplacement()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add blueprint genotype"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    QStringList joints;
    std::vector<int> indices;
    for (int ch : channels) {
        const QString joint = channelRefAt(clip.skeleton, ch).joint;
        if (!joints.contains(joint)) {
            joints << joint;
            indices.push_back(clip.skeleton.findJoint(joint));
        }
    }
    // Seed 2's blueprint: a displacement of every rotation channel of these joints, its Fourier
    // coefficients bound to genes in degrees, made at once.
    const QString name = freeDeformerName(mDocument->space(), tr("%1 blueprint").arg(bodyPartName(clip, indices)));
    if (const int genes = addGenotype(tr("Add Blueprint Genotype"), name, addBlueprintGenotype(mDocument->space(), clip, joints, name));
        genes > 0)
        mStatus->setText(tr("Added %1: %2 genes (Fourier coefficients in °) on %3; each channel's curve mutates as one")
                             .arg(name)
                             .arg(genes)
                             .arg(joints.join(QStringLiteral(", "))));
}

void MainWindow::addMirrorGene()
{
    const QString name = freeDeformerName(mDocument->space(), QStringLiteral("mirror"));
    if (addGenotype(tr("Add Mirror Gene"), name, evo::addMirrorGene(mDocument->space(), mDocument->input(), name)) > 0)
        mStatus->setText(tr("Added the gene %1: from 0.5 a child's left and right are swapped").arg(name));
}

int MainWindow::addGenotype(const QString& title, const QString& name, Result<SearchSpace> space)
{
    if (!space) {
        showError(title, space.error().message);
        return 0;
    }
    const int genes = int(space->genes.size() - mDocument->space().genes.size());
    if (Status s = mDocument->setSpace(space.value(), tr("Add %1 with %2 genes").arg(name).arg(genes)); !s) {
        showError(title, s.error().message);
        return 0;
    }
    return genes;
}

void MainWindow::bindSelectedPoint(bool time)
{
    const auto handle = mCurves->selectedHandle();
    if (!handle) {
        showError(tr("Bind gene"), tr("Click a lattice control point in the curve view first."));
        return;
    }
    const auto* lattice = std::get_if<LatticeDeformer>(&mDocument->space().deformers[size_t(handle->deformer)]);
    if (!lattice || handle->column == 0 || handle->column + 1 == lattice->columns) {
        showError(tr("Bind gene"), tr("The first and last columns of a lattice stay put; choose an inner point."));
        return;
    }
    const QString attribute = time ? QStringLiteral("t%1").arg(handle->column) : QStringLiteral("p%1_%2").arg(handle->column).arg(handle->row);
    bindGeneWithDialog(handle->deformer, attribute);
}

void MainWindow::bindAttribute()
{
    if (mDocument->space().deformers.empty()) {
        showError(tr("Bind gene"), tr("Add a deformer first."));
        return;
    }
    const auto handle = mCurves->selectedHandle();
    bindGeneWithDialog(handle ? handle->deformer : 0, QString());
}

void MainWindow::bindGeneWithDialog(int deformer, const QString& attribute)
{
    BindDialog dialog(mDocument->space(), mDocument->input(), deformer, attribute, this);
    if (!attribute.isEmpty() && !dialog.error().isEmpty()) {
        showError(tr("Cannot bind the gene"), dialog.error());
        return;
    }
    if (dialog.exec() != QDialog::Accepted)
        return;
    const std::optional<Gene> gene = dialog.gene();
    if (!gene)
        return;
    if (Status s = mDocument->bindGene(*gene); !s) {
        showError(tr("Cannot bind the gene"), s.error().message);
        return;
    }
    mStatus->setText(gene->links.empty() ? tr("Bound %1: %2 … %3 %4").arg(gene->name).arg(gene->minimum).arg(gene->maximum).arg(gene->unit)
                                         : tr("Bound %1 on both sides: %2 … %3 %4").arg(gene->name).arg(gene->minimum).arg(gene->maximum).arg(gene->unit));
}

void MainWindow::makeLoop()
{
    const Clip& clip = mDocument->input();
    auto loop = evo::makeLoop(clip);
    if (!loop) {
        showError(tr("Make Loop"), tr("No loop made: %1").arg(loop.error().message));
        return;
    }
    auto space = spaceOnExcerpt(mDocument->space(), clip.motion.frameCount(), loop->start, loop->end);
    if (!space) {
        showError(tr("Make Loop"), space.error().message);
        return;
    }
    const LoopResult& r = loop.value();
    if (Status s = mDocument->replaceClip(r.clip, space.value(), tr("Make Loop of frames %1–%2").arg(r.start).arg(r.end - 1)); !s) {
        showError(tr("Make Loop"), s.error().message);
        return;
    }
    mPlayback->setFrame(0);
    mStatus->setText(tr("Loop of frames %1–%2 (%3 frames): the wrap moves %4 % of body height, was %5 % (a frame's step: %6 %)")
                         .arg(r.start)
                         .arg(r.end - 1)
                         .arg(r.frames)
                         .arg(100.0 * r.wrapAfter, 0, 'f', 1)
                         .arg(100.0 * r.wrapBefore, 0, 'f', 1)
                         .arg(100.0 * r.typicalStep, 0, 'f', 1));
}

void MainWindow::mirrorClip()
{
    auto mirrored = evo::mirrorClip(mDocument->input());
    if (!mirrored) {
        showError(tr("Mirror"), tr("Cannot mirror this clip: %1").arg(mirrored.error().message));
        return;
    }
    if (Status s = mDocument->replaceClip(mirrored.value(), mDocument->space(), tr("Mirror Left and Right")); !s) {
        showError(tr("Mirror"), s.error().message);
        return;
    }
    mStatus->setText(tr("Mirrored: left and right traded places"));
}

void MainWindow::pinCurrentPose()
{
    const std::vector<int> channels = mChannels->selectedChannels();
    const int frame = int(std::lround(mPlayback->frame()));
    if (Status s = mDocument->pinPose(channels, frame); !s)
        showError(tr("Cannot pin the pose"), s.error().message);
    else
        mStatus->setText(tr("Pinned %1 channel(s) at frame %2").arg(channels.size()).arg(frame));
}

} // namespace evo
