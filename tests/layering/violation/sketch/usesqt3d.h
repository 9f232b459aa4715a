#pragma once
// A fixture for Layering.SketchWithQt3DIsCaught: sketch/ must stay Qt Gui only.
#include <Qt3DCore/QEntity>
