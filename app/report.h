// Files written by `scaffold reproduce`: results.json (deterministic for a seed), report.md
// (the paper's Tables 3-6 beside ours), the figures as PNG and SVG (app/report_figures.h), CSVs
// of every evaluation run, and the final sessions.
#pragma once
#include <string>
#include <vector>

#include "core/atomic_folder.h"
#include "sim/protocol.h"

namespace scaffold::app {

struct ReportInput {
  const sim::Track& track;
  std::string track_path;
  sim::ProtocolConfig cfg;
  const sim::ProtocolResult& res;
};

nlohmann::json resultsJson(const ReportInput& in);
std::string reportMarkdown(const ReportInput& in);
// The report's reading of the paper's ordering Demo Final < Feedback* < Feedback Final in
// completion (%): "holds", "holds but for a tie: ..." (Feedback* = Feedback Final) or "does not hold".
std::string orderingText(double demo_final, double feedback_star, double feedback_final);
void writeOutputs(const ReportInput& in, const std::string& dir);
// writeOutputs into the folder's staging place; a failure names the file in the target folder.
void writeStagedOutputs(const ReportInput& in, const core::StagedFolder& folder);
// Every file writeOutputs may write (the figures only in a build that draws them, fig3 only
// when there are selection runs): an earlier reproduction's folder holds nothing else and may
// be replaced whole.
const std::vector<std::string>& outputNames();

}  // namespace scaffold::app
