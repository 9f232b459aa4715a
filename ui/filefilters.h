#pragma once

#include <QString>

namespace evo {

// The file dialogs' filter lists (QFileDialog's ";;"-separated form), built from the format
// registry (libevo/io/motionformat.h): a format added there is offered here with no edit.
// The format names and the "Motion files" filter come untranslated from libevo; the rest is tr().

// Open: "MotionEvo projects and motions (*.motionevo <readablePatterns()>);;MotionEvo projects
// (*.motionevo);;" then readableFormatFilters(), then ";;All files (*)".
QString openFileFilters();
// Import Motion and New Project from Motion: readableFormatFilters() (all motion files first).
QString motionFileFilters();
// The Export dialog's Skeleton field: motionFileFilters() then ";;All files (*)".
QString skeletonFileFilters();

} // namespace evo
