/* Plugins that fail in every way a plugin can, for the PluginInstance tests.
 *   test.create_invalid   create() refuses a parameter combination: INVALID_PARAMETER
 *   test.create_error     create() fails for a reason that is not the scenario's: ERROR
 *   test.silent           evaluate() fails without set_error; commit() returns an unknown code
 *   test.evaluate_fails   evaluate() fails when input x > 1; commit() fails when t > 1
 *   test.nan              evaluate() returns OK with a NaN output (x > 0) or partial (x < 0)
 *   test.huge_message     evaluate() fails with a 1 MB message: 'x', then "é" repeated
 *   test.create_crash     create() writes through a NULL pointer (SIGSEGV)
 *   test.evaluate_abort   evaluate() calls abort() when input x > 1 (as an escaping C++
 *                         exception would, through std::terminate) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ftb_plugin.h"

#define NUMBER(x)                                   \
  {                                                 \
    .type = FTB_TYPE_NUMBER, .as = {.number = (x) } \
  }

static const ftb_param_desc_t ab_params[] = {
    {.struct_size = sizeof(ftb_param_desc_t),
     .name = "a",
     .type = FTB_TYPE_NUMBER,
     .unit = "m",
     .value = NUMBER(0.0),
     .doc = "Lower."},
    {.struct_size = sizeof(ftb_param_desc_t),
     .name = "b",
     .type = FTB_TYPE_NUMBER,
     .unit = "m",
     .value = NUMBER(1.0),
     .doc = "Upper."},
};
static const ftb_port_desc_t x_input[] = {
    {.struct_size = sizeof(ftb_port_desc_t), .name = "x", .unit = "", .doc = "In."},
};
static const ftb_port_desc_t y_output[] = {
    {.struct_size = sizeof(ftb_port_desc_t), .name = "y", .unit = "", .doc = "Out."},
};

typedef struct inst {
  const ftb_host_t* host;
} inst_t;

static ftb_status_t make(const ftb_host_t* host, ftb_instance_t** out) {
  inst_t* s = (inst_t*)calloc(1, sizeof *s);
  if (!s) return FTB_STATUS_ERROR;
  s->host = host;
  *out = (ftb_instance_t*)s;
  return FTB_STATUS_OK;
}

static ftb_status_t create_invalid(const ftb_plugin_t* p, const ftb_host_t* host,
                                   const ftb_value_t* params, ftb_instance_t** out) {
  char msg[128];
  (void)p;
  if (params[0].as.number > params[1].as.number) {
    snprintf(msg, sizeof msg, "a (%g m) must not exceed b (%g m)", params[0].as.number,
             params[1].as.number);
    host->set_error(host, msg);
    return FTB_STATUS_INVALID_PARAMETER;
  }
  return make(host, out);
}
static ftb_status_t create_error(const ftb_plugin_t* p, const ftb_host_t* host,
                                 const ftb_value_t* params, ftb_instance_t** out) {
  (void)p;
  (void)params;
  (void)out;
  host->set_error(host, "first message");
  host->set_error(host, "cannot open the calibration table"); /* the last one wins */
  return FTB_STATUS_ERROR;
}
static ftb_status_t create_keep(const ftb_plugin_t* p, const ftb_host_t* host,
                                const ftb_value_t* params, ftb_instance_t** out) {
  (void)p;
  (void)params;
  return make(host, out);
}
static void destroy(ftb_instance_t* instance) {
  free(instance);
}

static ftb_status_t eval_ok(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                            ftb_partials_t* partials) {
  (void)instance;
  (void)partials;
  out[0] = ctx->inputs[0];
  return FTB_STATUS_OK;
}
static ftb_status_t eval_silent(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                                ftb_partials_t* partials) {
  (void)instance;
  (void)ctx;
  (void)out;
  (void)partials;
  return FTB_STATUS_ERROR;
}
static ftb_status_t commit_odd(ftb_instance_t* instance, const ftb_context_t* ctx) {
  const inst_t* s = (const inst_t*)instance;
  (void)ctx;
  s->host->set_error(s->host, "odd");
  return 5;
}
static ftb_status_t eval_fails(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                               ftb_partials_t* partials) {
  const inst_t* s = (const inst_t*)instance;
  char msg[128];
  (void)partials;
  if (ctx->inputs[0] > 1.0) {
    snprintf(msg, sizeof msg, "x = %g exceeds 1", ctx->inputs[0]);
    s->host->set_error(s->host, msg);
    return FTB_STATUS_ERROR;
  }
  out[0] = ctx->inputs[0];
  return FTB_STATUS_OK;
}
static ftb_status_t commit_fails(ftb_instance_t* instance, const ftb_context_t* ctx) {
  const inst_t* s = (const inst_t*)instance;
  if (ctx->time_s > 1.0) {
    s->host->set_error(s->host, "commit refused after t = 1 s");
    return FTB_STATUS_ERROR;
  }
  return FTB_STATUS_OK;
}
static ftb_status_t eval_nan(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                             ftb_partials_t* partials) {
  (void)instance;
  out[0] = ctx->inputs[0] > 0.0 ? NAN : 1.0;
  if (partials && ctx->inputs[0] < 0.0) partials->d_dcrank_angle[0] = NAN;
  return FTB_STATUS_OK;
}

static ftb_status_t eval_huge(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                              ftb_partials_t* partials) {
  const inst_t* s = (const inst_t*)instance;
  const size_t pairs = 500000;
  char* msg = (char*)malloc(1 + 2 * pairs + 1);
  size_t k;
  (void)ctx;
  (void)out;
  (void)partials;
  if (!msg) return FTB_STATUS_ERROR;
  msg[0] = 'x';
  for (k = 0; k < pairs; ++k)
    memcpy(msg + 1 + 2 * k, "\xc3\xa9", 2);
  msg[1 + 2 * pairs] = '\0';
  s->host->set_error(s->host, msg);
  free(msg);
  return FTB_STATUS_ERROR;
}
static ftb_status_t create_crash(const ftb_plugin_t* p, const ftb_host_t* host,
                                 const ftb_value_t* params, ftb_instance_t** out) {
  volatile int* nowhere = NULL;
  (void)p;
  (void)host;
  (void)params;
  (void)out;
  *nowhere = 1;
  return FTB_STATUS_OK;
}
static ftb_status_t eval_abort(ftb_instance_t* instance, const ftb_context_t* ctx, double* out,
                               ftb_partials_t* partials) {
  (void)instance;
  (void)partials;
  if (ctx->inputs[0] > 1.0) abort();
  out[0] = ctx->inputs[0];
  return FTB_STATUS_OK;
}

#define PLUGIN(var, ID, NPARAM, PARAMS, CREATE, EVAL, COMMIT, FLAGS)    \
  static const ftb_plugin_t var = {.struct_size = sizeof(ftb_plugin_t), \
                                   .id = ID,                            \
                                   .version = "0.0.1",                  \
                                   .description = "Fails.",             \
                                   .flags = FLAGS,                      \
                                   .param_count = NPARAM,               \
                                   .params = PARAMS,                    \
                                   .input_count = 1,                    \
                                   .inputs = x_input,                   \
                                   .output_count = 1,                   \
                                   .outputs = y_output,                 \
                                   .create = CREATE,                    \
                                   .destroy = destroy,                  \
                                   .evaluate = EVAL,                    \
                                   .commit = COMMIT}

PLUGIN(p_invalid, "test.create_invalid", 2, ab_params, create_invalid, eval_ok, NULL, 0);
PLUGIN(p_error, "test.create_error", 0, NULL, create_error, eval_ok, NULL, 0);
PLUGIN(p_silent, "test.silent", 0, NULL, create_keep, eval_silent, commit_odd, 0);
PLUGIN(p_evalfail, "test.evaluate_fails", 0, NULL, create_keep, eval_fails, commit_fails, 0);
PLUGIN(p_nan, "test.nan", 0, NULL, create_keep, eval_nan, NULL, FTB_PLUGIN_PROVIDES_PARTIALS);
PLUGIN(p_huge, "test.huge_message", 0, NULL, create_keep, eval_huge, NULL, 0);
PLUGIN(p_crash, "test.create_crash", 0, NULL, create_crash, eval_ok, NULL, 0);
PLUGIN(p_abort, "test.evaluate_abort", 0, NULL, create_keep, eval_abort, NULL, 0);

static const ftb_plugin_t* const plugins[] = {&p_invalid, &p_error, &p_silent, &p_evalfail,
                                              &p_nan,     &p_huge,  &p_crash,  &p_abort};
static const ftb_plugin_library_t library = {FTB_ABI_VERSION, sizeof(ftb_plugin_library_t),
                                             sizeof plugins / sizeof plugins[0], plugins};

FTB_PLUGIN_EXPORT const ftb_plugin_library_t* ftb_plugin_entry(void) {
  return &library;
}
