#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <QImage>
#include <QSize>
#include <QStringList>

#include <vector>

namespace evo {

// Contact sheets (seed 1, figure 4): motions drawn as every 4th frame (at 30 fps; see
// sketchStep()) of a stick figure along its path, in a labelled grid. Used by
// `motionevo-cli sheet` and the app's Export Contact Sheet; needs a QGuiApplication for the
// labels, no display.

struct SheetMotion {
    QString label;
    Clip clip;
};

// The motions at `path`: a motion file (one, labelled with its file name), a .motionevo
// project (its library entries by name, or its input clip when the library is empty), or a
// folder (every motion file and project directly in it, by file name). At most `limit`
// motions; the rest are left out with a warning. Files in a folder that cannot be read are
// skipped with a warning naming them; an error when nothing could be read.
Result<std::vector<SheetMotion>> gatherSheetMotions(const QString& path, int limit = 100, QStringList* warnings = nullptr);

// The sheet: `columns` wide (0: as square as the count allows), cells of `cell` pixels.
QImage drawSheet(const std::vector<SheetMotion>& motions, QSize cell = QSize(320, 220), int columns = 0);

} // namespace evo
