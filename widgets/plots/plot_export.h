#pragma once

#include <QString>

class QCustomPlot;

namespace rivage {

// Writes the plot to `path` as PNG, SVG or PDF (by the suffix), whole or not at all (a
// temporary name, then a rename). Returns an empty string, or why it failed.
QString ExportPlot(QCustomPlot* plot, const QString& path);

// Gives the plot a context menu "Export as PNG, SVG or PDF…".
void AddExportMenu(QCustomPlot* plot);

}  // namespace rivage
