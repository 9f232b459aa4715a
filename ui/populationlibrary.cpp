// PopulationView's motion library: save the selection, rename, delete, breed from and play
// saved motions (split from populationview.cpp). Each edit is the controller's undo step.

#include "ui/populationview.h"

#include "ui/historypanels.h"
#include "ui/render/tileview.h"

namespace evo {

Status PopulationView::saveSelectionToLibrary(const QString& name)
{
    const size_t count = mController->selection().size();
    if (Status s = mController->saveSelectionToLibrary(name); !s)
        return s;
    warn(count == 1 ? tr("Saved “%1” to the library").arg(name.trimmed())
                    : tr("Saved %1 motions to the library as “%2 1” … “%2 %1”").arg(count).arg(name.trimmed()));
    return Ok{};
}

Status PopulationView::renameLibraryEntry(const QString& name, const QString& newName)
{
    if (Status s = mController->renameLibraryEntry(name, newName); !s)
        return s;
    if (mPlayingLibrary == name)
        mPlayingLibrary = newName.trimmed();
    updateInfo();
    return Ok{};
}

Status PopulationView::removeLibraryEntry(const QString& name)
{
    if (Status s = mController->removeLibraryEntry(name); !s)
        return s;
    if (mPlayingLibrary == name)
        playLibraryEntry({});
    warn(tr("Removed “%1” from the library (Ctrl+Z brings it back)").arg(name));
    return Ok{};
}

void PopulationView::playLibraryEntry(const QString& name)
{
    mPlayingLibrary = name;
    mFocus = -1; // one motion alone, then the whole grid again
    mCompare = {-1, -1};
    refresh(false);
    mTiles->frameAll();
}

} // namespace evo
