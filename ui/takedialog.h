#pragma once

#include <QString>

#include <vector>

class QWidget;

namespace evo {

// One animation of a motion file, as the take picker lists it.
struct TakeChoice {
    QString name;
    int frameCount = 0;
};

// Asks which of a file's takes to use: a list of names with their frame counts, `preselected`
// (an index, clamped) selected. Returns the chosen index, or -1 when the user cancelled.
int chooseTake(QWidget* parent, const QString& fileName, const std::vector<TakeChoice>& takes, int preselected);

} // namespace evo
