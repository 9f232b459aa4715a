#pragma once

// The shared main() of the GUI tests (support/guimain.cpp, evo_add_gui_test in
// tests/CMakeLists.txt).

namespace evo::test {

// Whether the test draws on a real window system (xcb with $DISPLAY set). Tests of views that
// need one skip without it; main() then runs them on the offscreen platform.
bool haveDisplay();

} // namespace evo::test
