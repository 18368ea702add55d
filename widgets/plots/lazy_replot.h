#pragma once

class QCustomPlot;

namespace rivage {

// Replots `plot` (queued) when it is on screen; a hidden one (a tab behind another, a closed
// dock) replots when it is next shown, so following the time cursor costs nothing there.
void ReplotWhenShown(QCustomPlot* plot);

}  // namespace rivage
