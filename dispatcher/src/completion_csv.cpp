#include "centibots/dispatch/completion_csv.hpp"

#include <algorithm>
#include <iomanip>

namespace centibots::dispatch {

void write_completions_csv(std::ostream& out, std::vector<CompletionRecord> records) {
  // Several dispatchers' records are merged by the caller; order them by time for plotting.
  std::stable_sort(records.begin(), records.end(),
                   [](const CompletionRecord& a, const CompletionRecord& b) {
                     return a.time_s < b.time_s;
                   });
  out << "time_s,job,robot,completed\n";
  std::size_t completed = 0;
  for (const auto& r : records) {
    out << std::setprecision(10) << r.time_s << ',' << r.job << ',' << r.robot << ','
        << ++completed << '\n';
  }
}

}  // namespace centibots::dispatch
