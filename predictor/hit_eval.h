#pragma once
// Sound scheduled ahead of a drum hit, and cancelled when the prediction was wrong (thesis
// sections 3.3-3.4, figs. 3-1 and 3-4 to 3-6), evaluated offline on a trace against a flat
// drum head at height H (z up).
//
// Definitions (fixed, so that methods compare alike):
// - True hits: the trace's own contacts with H: a stick rebounds at the head, so a contact
//   is a lowest sample whose V apex (the fall and rebound lines through the two samples on
//   each side, extended) lies at or below H + 4 mm; the apex is the contact time. Samples
//   below H (a trace whose head is not where the tip turns) are contacts too.
// - Pipeline: a decision made from the samples up to t takes effect at t + lead. A method
//   whose position predicted at sample t_k for t_k + lead enters the head (at or below H)
//   schedules a sound at t_k + lead, and re-arms once its prediction is back above
//   H + kRearmHeight (the strike rule of musicworld::StrikePolicy, the head its instrument).
//   `raw` has no prediction: it sees a contact in the samples (as the true hits are found)
//   two samples after the lowest one, and sounds at that time + lead.
// - Cancellation (`kalman_cancel`), by the policy sim_node runs live (musicworld/strike_policy.h):
//   the Kalman schedule, and beside it the multiple-model bank. A braking alarm of the bank at
//   sample t_j cancels every sound not yet released (released 5 ms before its time), unless
//   the bank's short-memory model puts the stick within kRearmHeight of the head (there the
//   braking is a strike's rebound). Another alarm (model switch, innovation outlier) cancels an
//   unreleased sound if the latest Kalman prediction (for t_j + lead), moved on by its
//   velocity, is in the head neither at the sound's time nor up to the match window after it.
//   The alarms of a sample act after its own prediction has scheduled (the poses of a sample
//   reach sim_node before its alarms). And at the last two samples before a sound's release,
//   the sound is cancelled if the stick, from where the bank's short-memory model puts it now
//   and at its velocity, reaches the head only later than arrival_tolerance_s after the
//   sound's time (the lead-0 pose that predictor_node publishes; a stick already in the head
//   has reached it); the schedule is then re-armed, and the next prediction still at or below
//   H schedules the stroke's sound again (a lead after that sample, as any decision), which
//   this check leaves alone (by its last samples the stick may have struck and rebounded). A
//   cancel message is not subject to the rendering pipeline's delay: it only has to arrive
//   before the release. Each cancelled sound keeps its evidence (musicworld::CancelEvidence:
//   the reason, the bank's model and alarm, the sigma), and the score gathers the sigmas by
//   reason.
// - Matching: a true hit, in time order, is matched by the nearest (not cancelled, not yet
//   matched) sound within 50 ms of it; the other sounds are false hits; the timing error is |sound
//   - true contact|; a hit is on time when that error is at most 10 ms.
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "musicworld/strike_policy.h"
#include "predictor/contact.h"
#include "predictor/predictors.h"
#include "predictor/rhythm.h"
#include "predictor/rhythm_bank.h"
#include "predictor/stroke_templates.h"
#include "predictor/trace.h"

namespace dsim::predictor {

struct HitEvalOptions {
  double lead_s = 1.0 / 15;
  double drum_height = 0.8;  // m
  double release_s = 0.005;  // a sound is released this long before its time
  double match_window_s = 0.05;
  double on_time_s = 0.010;
  // kalman_cancel: at the last two samples before a sound's release, a stick that by the bank's
  // short-memory model (where it is now, at its present velocity) reaches the head only later
  // than this after the sound's time has its sound cancelled. Between the on-time tolerance
  // and the match window: on the drummer's hits the estimate is within 15 ms of the sound's
  // time 95 % of the time, and for the feints the filter schedules early it is 25-100 ms late.
  double arrival_tolerance_s = 0.030;
  // When set, the head's height as known at each sample's time (a head learned causally from
  // the stream); else drum_height throughout.
  std::function<double(double)> head_at;
  static constexpr double kRearmHeight = 0.005;  // m above the head
  // A contact: a lowest sample within kSearchHeight of the head whose V apex (fall and
  // rebound lines extended) lies within kContactTolerance of it (a feint stops 1-3 cm above).
  static constexpr double kSearchHeight = 0.03;       // m
  static constexpr double kContactTolerance = 0.004;  // m
};

enum class HitMethod { kRaw, kSmoothVelocity, kKalman, kKalmanCancel };
const char* HitMethodName(HitMethod m);
const std::vector<HitMethod>& AllHitMethods();

struct ScheduledSound {
  double decided_t = 0;  // sample time of the decision (s)
  double t = 0;          // scheduled time (s)
  double velocity = 0;   // predicted downward speed at the head (m/s, > 0)
  bool cancelled = false;
  double cancelled_t = 0;
  musicworld::CancelEvidence evidence;  // why it was cancelled (when cancelled)
  bool again = false;    // scheduled again after a cancellation by the last-samples check
  bool retimed = false;  // cancelled for a sound re-decided at a later sample in its place
};

// The cancellations of one reason: how many, and how far outside its noise the evidence was
// (CancelEvidence::sigma: standard deviations for an alarm, tolerances for a late arrival).
struct CancelSummary {
  int count = 0;
  double sigma_min = 0, sigma_median = 0, sigma_p90 = 0, sigma_max = 0;  // 0 when count is 0
};
CancelSummary SummariseCancellations(const std::vector<double>& sigmas);

struct HitScore {
  int hits_true = 0;
  int hits_on_time = 0;
  int false_hits = 0;
  // The false hits by where they lie (kFalseNearS of a true hit): near a hit another sound
  // matched (a second sound of a stroke that sounded), near a missed hit (a sound too far from
  // its stroke's contact to match it), or near no hit (a stroke, or a motion, that struck
  // nothing). They sum to false_hits.
  int false_second = 0, false_mistimed = 0, false_phantom = 0;
  static constexpr double kFalseNearS = 0.15;
  int missed = 0;
  int sounds = 0;  // sounded (not cancelled)
  int cancelled = 0;
  int retimed = 0;  // of the cancelled, those re-decided at a later sample (ScheduledSound)
  // The evidence's sigma of each cancelled sound, by the reason (indexed by
  // musicworld::CancelReason), in the order of the sounds.
  std::array<std::vector<double>, musicworld::kCancelReasons> cancel_sigmas;
  double timing_error_ms_mean = 0;
  double timing_error_ms_p95 = 0;
  std::vector<double> errors_ms;  // of the matched hits, in the order of the true hits
};

// The apex (t, z) of the V that the lines through (a, b) and (c, d) make: where a stroke's fall
// and its rebound meet, the contact, which no sample need catch at 120 Hz (a stick at 2 m/s
// moves 17 mm between samples). False when the lines do not fall then rise, or meet outside
// b..c.
bool VApex(const TraceSample& a, const TraceSample& b, const TraceSample& c, const TraceSample& d,
           double* t, double* z);

std::vector<double> TrueHits(const Trace& trace, double drum_height);

std::vector<ScheduledSound> ScheduleSounds(const Trace& trace, HitMethod method,
                                           const PredictorConfig& config,
                                           const HitEvalOptions& options);

// Time-to-contact schedules (musicworld::StrikePolicy::OnContactForecast), one hand:
// - kContact: the hand's height fitted over its recent samples (ContactPredictor), the crossing
//   of the head solved for, the sound scheduled for it once within the lead and confident.
// - kRhythm: the rhythm prior alone (RhythmPrior: the kit's past hits, as they happen), the
//   limb's next predicted hit scheduled once within the lead.
// - kFused: the kinematic crossing and the rhythm prior's next hit, fused by inverse variance
//   where they agree within fuse_gate_sigmas (else the kinematic one alone); scheduled as
//   kContact.
// - kFusedCancel: kFused, and a pending sound cancelled on later forecasts (ContactRule::
//   cancel_sigmas, the stream's own noise scaling the clearance).
// - kRhythmBank: the rhythm bank alone (RhythmBank: the candidate with the best causal record on
//   the take's past hits), scheduled once within the lead where its score is at least
//   bank_min_score.
// - kContactBank: the hand's own fall says whether it strikes, the bank when: where the
//   kinematic fit has a crossing within its horizon (or the hand is in the head), the sound is
//   timed by the bank's candidate nearest to it among those scoring at least
//   contact_bank_min_score, where that lies within bank_gate_s of it; elsewhere, unless
//   bank_veto, by the kinematic crossing where it is within max_sigma_s; else none.
// - kTemplate: the hand's recent shape against the training takes' strokes (StrokeTemplates):
//   where at least template_min_p of the nearest templates have their hit within the lead (and
//   the interval to the next sample) of the sample, the sound is scheduled for their median
//   hit time. Nothing is scheduled without templates.
// - kTemplateRhythm: the templates say whether, the rhythm bank when: where at least
//   template_rhythm_min_p of the nearest templates have their hit within the lead, the sound
//   is scheduled for the bank's candidate nearest to their median hit time (among those
//   scoring at least template_rhythm_min_score), where it lies within template_rhythm_gate_s
//   of it; where none does, for the median itself if the share is at least template_alone_p
//   (above 1: never), else not at all.
//   With template_cancel_p > 0, a pending sound (not yet released) is cancelled at a later
//   sample where the templates' share falls below template_cancel_p (the stroke no longer looks
//   like one that ends in a hit: a feint's braking), and the key re-armed.
//   With template_retime_s > 0, a pending sound is re-decided at every later sample before its
//   release: where that sample's forecast (as above) would schedule a sound now, and that
//   sound, no earlier than a lead after the sample (as every decision), lies nearer to the
//   forecast's time than the pending one by more than template_retime_s, the pending one is
//   cancelled (retimed) and the new one scheduled in its place. So a sound decided early can
//   move later as the stroke's last samples come, and earlier only as far as a lead from the
//   sample that moves it.
enum class ContactMethod {
  kContact,
  kRhythm,
  kFused,
  kFusedCancel,
  kRhythmBank,
  kContactBank,
  kTemplate,
  kTemplateRhythm
};
const char* ContactMethodName(ContactMethod m);
const std::vector<ContactMethod>& AllContactMethods();

struct ContactScheduleOptions {
  double lead_s = 1.0 / 15;
  ContactOptions fit;
  RhythmOptions rhythm;
  double max_sigma_s = 1.0;       // the forecasts scheduled (kContact, kFused)
  double fuse_gate_sigmas = 3.0;  // kFused: the prior joins where within this many sigmas
  double cancel_sigmas = 3.0;     // kFusedCancel
  double release_s = 0.005;
  double arrival_tolerance_s = 0.020;   // kFusedCancel: the later forecast's slack (s)
  RhythmBankOptions bank;               // kRhythmBank, kContactBank (lead_s set from lead_s)
  double bank_min_score = 0.0;          // the bank speaks from this score on
  double bank_gate_s = 0.05;            // kContactBank: the bank times a crossing this near
  double contact_bank_min_score = 0.0;  // kContactBank: the candidates that may time it
  bool bank_veto = false;  // kContactBank: no sound where no candidate is near the crossing
  // kTemplate: the training takes' strokes (not owned; null: kTemplate schedules nothing), the
  // take whose templates are left out (the scored take's own, when it is a training take), and
  // the share of the neighbours that must agree on a hit within the lead.
  const StrokeTemplates* templates = nullptr;
  int exclude_take = -1;
  double template_min_p = 0.5;
  // kTemplateRhythm (above).
  double template_rhythm_min_p = 0.4;
  double template_rhythm_gate_s = 0.02;
  double template_rhythm_min_score = -1;
  double template_alone_p = 2;
  double template_cancel_p = 0;  // kTemplateRhythm; 0: no cancellation
  double template_retime_s = 0;  // kTemplateRhythm; 0: a sound is never re-decided
};

// One hand's trace (z up, the tracker's clock) against the head head_at(t) as known at t (NaN:
// none yet, nothing scheduled); lag_at(t): the tracker's lag behind the kit as known at t (the
// hand's contact on the tracker comes that long after the kit's), so that a sound is scheduled
// for the kit's time. kit_hits: the kit's hits (time, limb), in time order, each seen by the
// rhythm prior from known_t on (when its limb is known); limb: this hand's. Sounds are on the
// kit's clock.
struct KitHit {
  double t = 0;        // s, the kit's clock
  int limb = 0;        // the hand that struck it
  double known_t = 0;  // s: from when the hit and its limb are known (>= t)
};
std::vector<ScheduledSound> ScheduleContactSounds(const Trace& hand,
                                                  const std::function<double(double)>& head_at,
                                                  const std::function<double(double)>& lag_at,
                                                  std::vector<KitHit> kit_hits, int limb,
                                                  ContactMethod method,
                                                  const ContactScheduleOptions& options);

HitScore ScoreSounds(const std::vector<ScheduledSound>& sounds,
                     const std::vector<double>& true_hits, const HitEvalOptions& options);

// The score of a and b together (two hands, two takes): counts added, errors pooled.
HitScore MergeScores(const HitScore& a, const HitScore& b);

}  // namespace dsim::predictor
