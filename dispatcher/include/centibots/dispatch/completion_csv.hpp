#pragma once
// Completion records as CSV, the run record behind "jobs completed against time" (paper
// Fig. 8), readable by a spreadsheet, pandas or matplotlib as is.
#include <ostream>
#include <vector>

#include "centibots/dispatch/job_book.hpp"

namespace centibots::dispatch {

/// Header `time_s,job,robot,completed`; one row per record, sorted by time (stable), where
/// `completed` is the running count of jobs done.
void write_completions_csv(std::ostream& out, std::vector<CompletionRecord> records);

}  // namespace centibots::dispatch
