// The reproduction report's figures (Figs. 3-8): what each shows, built from a protocol's
// result and handed to the build's figure writer (app/figures.h).
#pragma once
#include <string>
#include <vector>

#include "app/report.h"

namespace scaffold::app {

// Writes figN_*.png and .svg into dir when this build draws figures; otherwise nothing.
void writeReportFigures(const ReportInput& in, const std::string& dir);
// report.md's "Figures" section: the SVGs embedded, or the line saying they were not drawn.
std::string reportFiguresMarkdown(const ReportInput& in);
// The stems (without .png, .svg) writeReportFigures may write (fig3_selection only when the
// result has selection runs).
const std::vector<std::string>& reportFigureStems();

}  // namespace scaffold::app
