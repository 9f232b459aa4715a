// PopulationView's motion library: save the selection, rename, delete, breed from and play
// saved motions (split from populationview.cpp). Each edit is one undo step (commitSession()).

#include "ui/populationview.h"

#include "ui/historypanels.h"
#include "ui/render/characterscene.h"

#include <QRegularExpression>

namespace evo {

Status PopulationView::saveSelectionToLibrary(const QString& name)
{
    if (!mSession || mSession->current() < 0 || mSelected.empty())
        return Error{QString(), 0, tr("select the individuals to save first")};
    if (name.isEmpty())
        return Error{QString(), 0, tr("a library motion needs a name")};
    // Tried on a copy first so that a refused name saves nothing; then added in place, since a
    // running breed reads the session's evaluator (assigning the copy would replace it).
    EvolutionSession edited = *mSession;
    const QStringList tags{tr("generation %1").arg(mSession->current())};
    auto entry = [&](size_t k) { return mSelected.size() == 1 ? name : QStringLiteral("%1 %2").arg(name).arg(k + 1); };
    for (size_t k = 0; k < mSelected.size(); ++k)
        if (Status s = edited.addToLibrary(mSelected[k], entry(k), tags); !s)
            return s;
    for (size_t k = 0; k < mSelected.size(); ++k)
        (void)mSession->addToLibrary(mSelected[k], entry(k), tags);
    commitSession(mSelected.size() == 1 ? tr("Save “%1” to the library").arg(name)
                                        : tr("Save %1 motions to the library").arg(mSelected.size()));
    mLibrary->setLibrary(mSession.get());
    return Ok{};
}

Status PopulationView::renameLibraryEntry(const QString& name, const QString& newName)
{
    if (!mSession)
        return Error{QString(), 0, tr("there is no library in this project")};
    if (Status s = mSession->renameInLibrary(name, newName); !s)
        return s;
    if (mPlayingLibrary == name)
        mPlayingLibrary = newName;
    QStringList parents = mLibrary->parents();
    parents.replaceInStrings(QRegularExpression(QStringLiteral("^%1$").arg(QRegularExpression::escape(name))), newName);
    commitSession(tr("Rename “%1” to “%2”").arg(name, newName));
    mLibrary->setLibrary(mSession.get());
    mLibrary->setParents(parents);
    updateInfo();
    return Ok{};
}

Status PopulationView::removeLibraryEntry(const QString& name)
{
    if (!mSession)
        return Error{QString(), 0, tr("there is no library in this project")};
    if (Status s = mSession->removeFromLibrary(name); !s)
        return s;
    commitSession(tr("Delete “%1” from the library").arg(name));
    if (mPlayingLibrary == name)
        playLibraryEntry({});
    mLibrary->setLibrary(mSession.get());
    updateInfo();
    return Ok{};
}

void PopulationView::setLibraryParents(const QStringList& names)
{
    mLibrary->setParents(names);
    updateInfo();
}

QStringList PopulationView::libraryParents() const
{
    return mLibrary->parents();
}

void PopulationView::playLibraryEntry(const QString& name)
{
    mPlayingLibrary = name;
    mFocus = -1; // one motion alone, then the whole grid again
    refresh(false);
    mScene->frameAll();
}

} // namespace evo
