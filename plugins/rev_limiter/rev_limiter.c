/*
 * ftb.rev_limiter — ignition-cut rev limiter with hysteresis (shipped plugin, C99).
 *
 * A two-state latch on the crank speed omega (from the step context), the classic ignition-cut
 * limiter of racing ECUs (Bosch, "Automotive Handbook", 10th ed., 2018, "Ignition" / "Engine
 * speed limitation": ignition or injection is suppressed above the maximum speed and resumed
 * below it by a hysteresis band):
 *
 *   L_{n+1} = CUT   if L_n = ON  and omega_{n+1} > limit_speed
 *   L_{n+1} = ON    if L_n = CUT and omega_{n+1} < limit_speed - hysteresis
 *   L_{n+1} = L_n   otherwise (inside the band the state holds)
 *
 * with omega_{n+1} the magnitude of the converged crank speed at the end of step n -> n+1 (an
 * ECU's speed from the crank-tooth period has no sign: a crank driven backwards past the limit,
 * e.g. by a dyno, is cut as well).
 *
 * Latched on commit: the latch changes ONLY in commit(), with the converged speed, and
 * evaluate() returns the COMMITTED latch, never a crossing inside the step being solved. So the
 * ignition signal is constant during a step's Newton iterations (a cylinder force that switched
 * between iterates would make Newton chatter), and a crossing found at the end of step n is seen
 * by the steps from n+1 on: one step of delay, microseconds against the tens of milliseconds of
 * an engine cycle (a real ECU decides per cycle). evaluate() reads neither the speed nor the
 * step size, so any number of evaluates followed by one commit equals one evaluate and commit.
 *
 * Start: ignition on (L_0 = ON); the host never commits t0, so an engine that starts above the
 * limit is cut from the second step on.
 *
 * Input `enable` (0/1, default 1): below 0.5 the limiter is out of the loop: `ignition` is 1 at
 * once and commit() resets the latch to ON, so re-enabling starts with the ignition on and cuts
 * from the step after the first committed speed above the limit.
 *
 * A non-finite `enable` (evaluate, commit) or crank speed (commit) is an error naming it: a NaN
 * enable would otherwise read as "limiter off" and let the engine overspeed unnoticed.
 *
 * Output `ignition` is 0/1 (wire it to ftb.cylinder_pressure's `ignition` input). It is a
 * step function of the speed, so there are no partial derivatives.
 */
#include <math.h>
#include <stdlib.h>

#include "plugin_support.h"

enum { P_LIMIT_SPEED, P_HYSTERESIS, P_COUNT };
enum { IN_ENABLE, IN_COUNT };
enum { OUT_IGNITION, OUT_COUNT };

static const ftb_param_desc_t rev_limiter_params[P_COUNT] = {
    [P_LIMIT_SPEED] = PS_REQUIRED_NUMBER_MIN(
        "limit_speed", "rad/s", 0.0,
        "Crank speed above which the ignition is cut (e.g. \"14500 rpm\"); must be > 0."),
    [P_HYSTERESIS] = PS_NUMBER_MIN(
        "hysteresis", "rad/s", 20.943951023931955, 0.0,
        "Width of the band below limit_speed: the ignition comes back on below limit_speed - "
        "hysteresis (default 200 rpm); 0 <= hysteresis < limit_speed."),
};

static const ftb_port_desc_t rev_limiter_inputs[IN_COUNT] = {
    [IN_ENABLE] = PS_INPUT("enable", "", 1.0,
                           "1: limiter active; 0: ignition always on and the latch reset."),
};

static const ftb_port_desc_t rev_limiter_outputs[OUT_COUNT] = {
    [OUT_IGNITION] =
        PS_OUTPUT("ignition", "",
                  "1: ignition on, 0: cut; the latch committed at the end of the previous step."),
};

typedef struct rev_limiter {
  const ftb_host_t* host;
  double limit_speed; /* [rad/s] */
  double on_speed;    /* limit_speed - hysteresis [rad/s] */
  int ignition_on;    /* the committed latch L_n: 1 = ON, 0 = CUT */
} rev_limiter_t;

static ftb_status_t rev_limiter_create(const ftb_plugin_t* plugin, const ftb_host_t* host,
                                       const ftb_value_t* params, ftb_instance_t** out) {
  rev_limiter_t* s;
  const double limit = params[P_LIMIT_SPEED].as.number;
  const double hysteresis = params[P_HYSTERESIS].as.number;
  (void)plugin;
  /* The schema keeps both >= 0; what it cannot say is checked here. */
  if (!(limit > 0.0)) {
    host->set_error(host, "limit_speed must be > 0 (the ignition would be cut at standstill)");
    return FTB_STATUS_INVALID_PARAMETER;
  }
  if (!(hysteresis >= 0.0 && hysteresis < limit)) {
    ps_set_errorf(host,
                  "hysteresis (%g rad/s) must be >= 0 and smaller than limit_speed (%g rad/s): "
                  "the ignition comes back on below limit_speed - hysteresis",
                  hysteresis, limit);
    return FTB_STATUS_INVALID_PARAMETER;
  }
  s = (rev_limiter_t*)calloc(1, sizeof *s);
  if (!s) {
    host->set_error(host, "out of memory");
    return FTB_STATUS_ERROR;
  }
  s->host = host;
  s->limit_speed = limit;
  s->on_speed = limit - hysteresis;
  s->ignition_on = 1;
  *out = (ftb_instance_t*)s;
  return FTB_STATUS_OK;
}

static void rev_limiter_destroy(ftb_instance_t* instance) {
  free(instance);
}

static ftb_status_t rev_limiter_evaluate(ftb_instance_t* instance, const ftb_context_t* ctx,
                                         double* outputs, ftb_partials_t* partials) {
  const rev_limiter_t* s = (const rev_limiter_t*)instance;
  (void)partials;
  if (ps_require_finite_inputs(s->host, rev_limiter_inputs, ctx)) return FTB_STATUS_ERROR;
  /* The committed latch only: a crossing inside this step shows from the next step on. */
  outputs[OUT_IGNITION] = (!ps_is_on(ctx->inputs[IN_ENABLE]) || s->ignition_on) ? 1.0 : 0.0;
  return FTB_STATUS_OK;
}

static ftb_status_t rev_limiter_commit(ftb_instance_t* instance, const ftb_context_t* ctx) {
  rev_limiter_t* s = (rev_limiter_t*)instance;
  const double omega = fabs(ctx->crank_speed_rad_s);
  if (ps_require_finite_inputs(s->host, rev_limiter_inputs, ctx) ||
      ps_require_finite(s->host, omega, "crank speed"))
    return FTB_STATUS_ERROR;
  if (!ps_is_on(ctx->inputs[IN_ENABLE]))
    s->ignition_on = 1;
  else if (s->ignition_on && omega > s->limit_speed)
    s->ignition_on = 0;
  else if (!s->ignition_on && omega < s->on_speed)
    s->ignition_on = 1;
  return FTB_STATUS_OK;
}

static const ftb_plugin_t rev_limiter_plugin = {
    .struct_size = sizeof(ftb_plugin_t),
    .id = "ftb.rev_limiter",
    .version = "1.0.0",
    .description =
        "Ignition-cut rev limiter: ignition 0 above limit_speed, back to 1 below "
        "limit_speed - hysteresis; the latch advances on commit (seen from the next step).",
    .flags = 0,
    .param_count = P_COUNT,
    .params = rev_limiter_params,
    .input_count = IN_COUNT,
    .inputs = rev_limiter_inputs,
    .output_count = OUT_COUNT,
    .outputs = rev_limiter_outputs,
    .create = rev_limiter_create,
    .destroy = rev_limiter_destroy,
    .evaluate = rev_limiter_evaluate,
    .commit = rev_limiter_commit,
    .get_extension = NULL,
};

PS_SINGLE_PLUGIN_LIBRARY(rev_limiter_plugin)
