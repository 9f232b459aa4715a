// PopulationView's grid (split from populationview.cpp): the tiles from the poses with each
// individual's marks, what the enlarged or compared individuals show over them, and the
// thumbnails of the history and the library. The analysis of the shown individual (its filter
// report: ZMP, support, contacts, frames over a tolerance) runs in the background.

#include "ui/populationview.h"

#include "ui/document.h"
#include "sketch/charactermesh.h"
#include "ui/render/playback.h"
#include "sketch/posesketch.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/filters/contacts.h"
#include "libevo/io/filterreport.h"

#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace evo {

namespace {

// A tile's body colour by state: a designer reads these at a glance (the frame and badges add more).
const QColor kBodyColour(224, 138, 60);
const QColor kSelectedColour(255, 196, 80); // with the ring: clear at a glance
const QColor kBestEffortColour(150, 120, 120);
const QColor kFrozenJointColour(110, 175, 255); // a joint whose mutation is off

const QColor kKeptColour(190, 160, 120);       // a parent carried over unchanged

QColor bodyColourFor(unsigned marks)
{
    if (hasMark(marks, TileMark::Selected))
        return kSelectedColour;
    if (hasMark(marks, TileMark::BestEffort))
        return kBestEffortColour;
    if (hasMark(marks, TileMark::Kept))
        return kKeptColour;
    return kBodyColour;
}

QString captionFor(unsigned marks)
{
    if (hasMark(marks, TileMark::BestEffort))
        return PopulationView::tr("best effort");
    if (hasMark(marks, TileMark::Kept))
        return PopulationView::tr("kept");
    if (hasMark(marks, TileMark::Replaced))
        return PopulationView::tr("replaced");
    return {};
}

} // namespace

unsigned PopulationView::marksOf(int individual) const
{
    const EvolutionSession* session = mController->session();
    if (!session || session->current() < 0 || individual < 0 || individual >= mController->individualCount())
        return 0;
    const Generation& g = session->currentGeneration();
    const Individual& ind = g.individuals[size_t(individual)];
    unsigned marks = 0;
    if (mController->isSelected(individual))
        marks |= unsigned(TileMark::Selected);
    if (ind.elite)
        marks |= unsigned(TileMark::Kept);
    else if (ind.bestEffort)
        marks |= unsigned(TileMark::BestEffort);
    else if (ind.tries > 1)
        marks |= unsigned(TileMark::Replaced);
    if (individual == mController->currentIndividual())
        marks |= unsigned(TileMark::Current);
    for (const LibraryEntry& e : session->library())
        if (e.generation == g.id && e.individual == individual)
            marks |= unsigned(TileMark::InLibrary);
    return marks;
}

void PopulationView::rebuildTiles()
{
    std::vector<Tile> tiles;
    const EvolutionSession* session = mController->session();
    if (session) {
        const Skeleton& skeleton = session->evaluator().phenotyper().input().skeleton;
        std::vector<QColor> jointColours;
        if (!session->ga.frozenJoints.isEmpty()) {
            jointColours.resize(size_t(skeleton.jointCount()));
            for (int j = 0; j < skeleton.jointCount(); ++j)
                if (session->ga.frozenJoints.contains(skeleton.joint(j).name))
                    jointColours[size_t(j)] = kFrozenJointColour;
        }
        if (mLibraryPoses) {
            Tile t;
            t.skeleton = &skeleton;
            t.poses = inPlace(mLibraryPoses, mController->body().upAxis, mController->body().height);
            t.sketchPoses = mLibraryPoses;
            t.label = mPlayingLibrary;
            t.colour = kBodyColour;
            tiles.push_back(std::move(t));
        } else if (session->current() >= 0) {
            for (int i = 0; i < int(mGridPoses.size()); ++i) {
                Tile t;
                t.skeleton = &skeleton;
                t.poses = mGridPoses[size_t(i)];
                t.sketchPoses = mPoses[size_t(i)];
                t.jointColours = jointColours;
                t.speed = size_t(i) < mSpeeds.size() ? mSpeeds[size_t(i)] : 1.0;
                t.label = QString::number(i);
                t.marks = marksOf(i);
                t.colour = bodyColourFor(t.marks);
                t.caption = captionFor(t.marks);
                if (i == mAnalysis.individual && mAnalysis.generation == session->current())
                    t.overlay = mAnalysis.overlay;
                tiles.push_back(std::move(t));
            }
        }
    }
    mTiles->setTiles(std::move(tiles), mController->body());
    mTiles->setSketchbook(mSketchbook);
    showTiles();
    mTiles->setTime(mPlayback->frame());
}

void PopulationView::updateMarks()
{
    if (!mPlayingLibrary.isEmpty())
        return;
    for (int i = 0; i < mTiles->tileCount() && i < mController->individualCount(); ++i) {
        const unsigned marks = marksOf(i);
        mTiles->updateMarks(i, marks, bodyColourFor(marks), captionFor(marks));
    }
}

void PopulationView::showTiles()
{
    if (!mPlayingLibrary.isEmpty())
        mTiles->setShown({});
    else if (mFocus >= 0)
        mTiles->setShown({mFocus});
    else if (mCompare.first >= 0)
        mTiles->setShown({mCompare.first, mCompare.second});
    else
        mTiles->setShown({});
}

int PopulationView::analysedIndividual() const
{
    if (!mPlayingLibrary.isEmpty())
        return -1;
    if (mFocus >= 0)
        return mFocus;
    if (mCompare.first >= 0)
        return mCompare.first;
    return mController->currentIndividual();
}

void PopulationView::analyse()
{
    const EvolutionSession* session = mController->session();
    const int individual = analysedIndividual();
    mAnalysisWanted = individual;
    if (!session || individual < 0 || individual >= int(mPoses.size())) {
        mTimeline->setMarks({});
        return;
    }
    if (mAnalysis.individual == individual && mAnalysis.generation == session->current()) {
        return; // already judged
    }
    if (mAnalysisWatcher.isRunning())
        return; // applyAnalysis() starts the one wanted now
    // Everything the job needs, copied: it runs while the designer goes on.
    const int generation = session->current();
    const Clip input = mDocument->project().input;
    const Clip child = mController->clipWith(mController->motionOf(individual));
    const FilterSettings settings = session->currentGeneration().filters;
    const std::shared_ptr<const Poses> poses = mPoses[size_t(individual)];
    const double speed = size_t(individual) < mSpeeds.size() ? mSpeeds[size_t(individual)] : 1.0;
    const BodyFrame body = mController->body();
    mAnalysisWatcher.setFuture(QtConcurrent::run([=] {
        Analysis a;
        a.individual = individual;
        a.generation = generation;
        auto report = filterReport(child, settings, child.motion.frameCount() == input.motion.frameCount() ? &input : nullptr);
        if (!report)
            return a;
        const Eigen::Matrix3d axes = sceneAxes(body.upAxis);
        const std::vector<Eigen::Vector3d> travel = groundTravel(*poses, body.upAxis, body.height);
        const BalanceResult& balance = report->judgement.balance;
        // Ground-plane (u, v) back to a point of the file at the ground's level, then the scene's
        // axes, less the travel the in-place grid takes out.
        const int u = body.upAxis == 0 ? 1 : 0, v = body.upAxis == 2 ? 1 : 2;
        auto onGround = [&](const Eigen::Vector2d& p, int f) {
            Eigen::Vector3d file = Eigen::Vector3d::Zero();
            file[u] = p.x();
            file[v] = p.y();
            file[body.upAxis] = balance.groundLevel;
            if (!travel.empty())
                file -= travel[size_t(std::clamp(f, 0, int(travel.size()) - 1))];
            return Eigen::Vector3d(axes * file);
        };
        for (int f = 0; f < int(balance.zmp.size()); ++f)
            a.overlay.zmp.push_back(balance.zmp[size_t(f)] ? std::optional<Eigen::Vector3d>(onGround(*balance.zmp[size_t(f)], f))
                                                           : std::nullopt);
        for (int f = 0; f < int(balance.support.size()); ++f) {
            std::vector<Eigen::Vector3d> polygon;
            for (const Eigen::Vector2d& p : balance.support[size_t(f)])
                polygon.push_back(onGround(p, f));
            a.overlay.support.push_back(std::move(polygon));
        }
        const FootPoints feet = footPoints(child.skeleton);
        for (int f = 0; f < int(balance.contacts.size()) && f < poses->frameCount; ++f) {
            std::vector<Eigen::Vector3d> points;
            for (int id : balance.contacts[size_t(f)]) {
                Eigen::Vector3d p = contactPointPosition(*poses, f, id);
                if (!travel.empty())
                    p -= travel[size_t(f)];
                points.push_back(axes * p);
            }
            a.overlay.contacts.push_back(std::move(points));
        }
        // The failing frames, in the view's frames (a faster tempo plays its frames sooner).
        for (const FailingSpan& span : failingSpans(report.value(), child.motion.frameTime())) {
            const FilterDescriptor* d = nullptr;
            for (const FilterDescriptor& x : filterTable())
                if (x.id == span.filter)
                    d = &x;
            const QColor colour = span.filter == FilterId::Balance     ? QColor(220, 90, 60)
                                  : span.filter == FilterId::Collision ? QColor(170, 80, 200)
                                                                       : QColor(60, 140, 220);
            const QString label = span.first == span.last
                                      ? tr("#%1: %2 over its tolerance at frame %3").arg(individual).arg(tr(d->label).toLower()).arg(span.first)
                                      : tr("#%1: %2 over its tolerance at frames %3–%4")
                                            .arg(individual)
                                            .arg(tr(d->label).toLower())
                                            .arg(span.first)
                                            .arg(span.last);
            a.marks.push_back({int(std::floor(span.first / speed)), int(std::ceil(span.last / speed)), colour, label});
        }
        return a;
    }));
}

void PopulationView::applyAnalysis()
{
    Analysis a = mAnalysisWatcher.result();
    const EvolutionSession* session = mController->session();
    if (session && a.generation == session->current() && a.individual >= 0) {
        mAnalysis = std::move(a);
        if (mAnalysis.individual == analysedIndividual()) {
            mTimeline->setMarks(mAnalysis.marks);
            rebuildTiles(); // its overlay
        }
    }
    if (mAnalysisWanted != mAnalysis.individual || !session || mAnalysis.generation != session->current())
        analyse();
}

QIcon PopulationView::thumbnail(int generation)
{
    const EvolutionSession* session = mController->session();
    if (!session || generation < 0 || generation >= int(session->generations().size()))
        return {};
    const Generation& g = session->generations()[size_t(generation)];
    if (g.individuals.empty())
        return {};
    // What this generation is about: the first individual that its children were bred from
    // (a parent the designer picked), else its first child that is not a kept parent.
    const Genome* genome = &g.individuals.front().genome;
    bool found = false;
    for (const Generation& child : session->generations())
        if (child.parentGeneration == g.id && !child.parents.empty()) {
            for (const Individual& ind : g.individuals)
                if (ind.genome == child.parents.front().genome) {
                    genome = &ind.genome;
                    found = true;
                    break;
                }
            if (found)
                break;
        }
    if (!found)
        for (const Individual& ind : g.individuals)
            if (!ind.elite) {
                genome = &ind.genome;
                break;
            }
    QByteArray key(reinterpret_cast<const char*>(genome->data()), qsizetype(genome->size() * sizeof(double)));
    key.prepend(QByteArray::number(generation) + ':');
    if (auto it = mThumbnails.constFind(key); it != mThumbnails.constEnd())
        return *it;
    const Phenotyper& phenotyper = session->evaluator().phenotyper();
    const Poses poses = computePoses(mController->clipWith(session->evaluator().phenotype(*genome, session->filters)), true);
    const QIcon icon(QPixmap::fromImage(poseImage(phenotyper.input().skeleton, poses, poses.frameCount / 3, QSize(64, 64))));
    mThumbnails.insert(key, icon);
    return icon;
}

QIcon PopulationView::libraryThumbnail(int entry)
{
    const EvolutionSession* session = mController->session();
    if (!session || entry < 0 || entry >= int(session->library().size()))
        return {};
    const LibraryEntry& e = session->library()[size_t(entry)];
    QByteArray key = QByteArray("library:") + e.name.toUtf8();
    key += QByteArray(reinterpret_cast<const char*>(e.genome.data()), qsizetype(e.genome.size() * sizeof(double)));
    if (auto it = mThumbnails.constFind(key); it != mThumbnails.constEnd())
        return *it;
    const Poses poses = computePoses(mController->clipWith(e.motion), true);
    const QIcon icon(QPixmap::fromImage(
        poseImage(session->evaluator().phenotyper().input().skeleton, poses, poses.frameCount / 3, QSize(48, 48))));
    mThumbnails.insert(key, icon);
    return icon;
}

} // namespace evo
