// run_preview.
#include "setplay/preview/preview.hpp"

#include "simulation.hpp"

namespace setplay::preview {

PreviewSummary run_preview_records(const Setplay& setplay, const Scenario& scenario,
                                   const PreviewOptions& options, const TraceRecordSink& sink) {
  const std::string& profile_name = options.profile_override.empty() ? scenario.profile : options.profile_override;
  const FieldProfile* profile = find_profile(profile_name);
  auto fail = [&](std::string reason) {
    PreviewSummary summary;
    summary.outcome = Outcome::error;
    summary.reason = std::move(reason);
    const TraceRecord record(summary);
    if (sink) sink(record, encode_trace_record(record));
    return summary;
  };
  if (!profile) return fail("unknown field profile `" + profile_name + "`");
  Simulation simulation(setplay, scenario, *profile, options, sink);
  if (const auto ready = simulation.setup(); !ready) return fail(ready.error().message);
  return simulation.run();
}

PreviewSummary run_preview(const Setplay& setplay, const Scenario& scenario,
                           const PreviewOptions& options, const TraceSink& sink) {
  return run_preview_records(setplay, scenario, options, [&](const TraceRecord&, const std::string& line) {
    return !sink || sink(line);
  });
}

}  // namespace setplay::preview
