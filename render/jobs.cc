#include "render/jobs.h"

#include <cmath>
#include <string>

#include "render/error.h"
#include "render/recorder.h"
#include "render/session.h"

namespace finwing::render {
namespace {

void CheckPeriod(double period, int count, const std::string& what) {
  if (count < 1) {
    throw RenderError(what + " " + std::to_string(count) +
                      ": the number of instants must be >= 1");
  }
  if (!(period > 0) || !std::isfinite(period)) {
    throw RenderError(what + ": the period must be > 0 s; the model has no " +
                      "gait servo, give --period S");
  }
}

}  // namespace

std::vector<double> PeriodTimes(double start, double period, int count) {
  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(start + k * period / count);
  return times;
}

Image RenderStill(Simulation& sim, const CommonJob& job) {
  Session s(sim, job, 0);
  const std::vector<Instant> instants = s.recorder.Record({job.start});
  s.Prepare(instants);
  std::vector<Caption> captions = s.LegendCaption(instants);
  captions.push_back({mjGRID_TOPLEFT, "t", Fixed(instants[0].time, 3) + " s"});
  return DrawInstant(*s.renderer, s.camera, s.recorder, instants[0], s.scratch,
                     s.style, captions);
}

Image RenderMontage(Simulation& sim, const MontageJob& job) {
  CheckPeriod(job.period, job.count, "--montage");
  const GridLayout layout =
      MontageLayout(job.count, job.common.size.width, job.common.size.height,
                    job.gap, job.columns);
  Session s(sim, job.common, 0);
  const std::vector<Instant> instants =
      s.recorder.Record(PeriodTimes(job.common.start, job.period, job.count));
  s.Prepare(instants);
  std::vector<Image> panels;
  const std::vector<Caption> legend = s.LegendCaption(instants);
  for (int k = 0; k < job.count; ++k) {
    std::vector<Caption> captions = legend;
    captions.push_back(
        {mjGRID_TOPLEFT,
         "phase " + std::to_string(k) + "/" + std::to_string(job.count),
         Fixed(360.0 * k / job.count, 1) +
             " deg   t = " + Fixed(instants[k].time, 3) + " s"});
    panels.push_back(DrawInstant(*s.renderer, s.camera, s.recorder, instants[k],
                                 s.scratch, s.style, captions));
  }
  return ComposeGrid(panels, layout);
}

Image RenderStrobe(Simulation& sim, const StrobeJob& job) {
  CheckPeriod(job.period, job.count, "--strobe");
  Session s(sim, job.common, job.count);
  const std::vector<Instant> instants =
      s.recorder.Record(PeriodTimes(job.common.start, job.period, job.count));
  s.Prepare(instants);
  const StrobeFrame frame = job.frame.value_or(DefaultStrobeFrame(sim.model()));
  std::vector<Caption> captions;
  if (frame == StrobeFrame::kWorld) captions = s.LegendCaption(instants, false);
  captions.push_back(
      {mjGRID_TOPLEFT,
       std::to_string(job.count) + " instants over " + Fixed(job.period, 3) +
           " s",
       frame == StrobeFrame::kBody ? "body frame" : "world frame"});
  return DrawStrobe(*s.renderer, s.camera, s.recorder, instants, s.scratch,
                    s.style, frame, captions);
}

}  // namespace finwing::render
