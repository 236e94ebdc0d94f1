#pragma once
// The report of `seaway waves` (apps/waves_study.h): the short-record warning, the plot, and the
// component table and summary (or one JSON document) on stdout.
#include "apps/waves_study.h"

namespace seaway::apps {

/// Warns on stderr when the record is too short for a Tz, writes req.plot (the target and
/// realised spectrum and η(t) at the first point), then prints the components, the summary, the
/// crests and the record (req.json: one JSON document). Returns the exit code (0).
int write_waves_report(const WavesRequest& req, const WavesStudy& study);

}  // namespace seaway::apps
