/* machine: the registry of machines and the dispatch through their operations (machine.h). */
#include "machine.h"

#include <stdlib.h>
#include <string.h>
#include <stdio.h>

/* Every kind of machine: a new one adds its operations here (and its own files). The first is
 * the default of [machine] kind. */
static const cd_machine_ops *const registry[] = {&cd_machine_a_ops, &cd_machine_b_ops};
#define N_KINDS (sizeof registry / sizeof registry[0])

int cd_machine_build(cd_machine *m, cd_params *p, char *err, size_t errlen)
{
    const char *kinds[N_KINDS + 1];
    int kind = 0;
    memset(m, 0, sizeof *m);
    for (size_t i = 0; i < N_KINDS; i++)
        kinds[i] = registry[i]->kind;
    kinds[N_KINDS] = NULL;
    if (cd_params_get_choice(p, "machine", "kind", kinds, &kind, err, errlen) < 0)
        return -1;
    m->ops = registry[kind];
    if (!(m->impl = calloc(1, m->ops->size))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (m->ops->build(m->impl, p, err, errlen) != 0) {
        free(m->impl); /* a failed build has freed what it made */
        memset(m, 0, sizeof *m);
        return -1;
    }
    m->ops->publish(m->impl, m);
    return 0;
}

void cd_machine_free(cd_machine *m)
{
    if (!m || !m->ops)
        return;
    m->ops->free(m->impl);
    free(m->impl);
    memset(m, 0, sizeof *m);
}

void cd_machine_initial_state(const cd_machine *m, double *y) { m->ops->initial_state(m->impl, y); }

int cd_machine_atol(const cd_machine *m, cd_params *p, double *atol, char *err, size_t errlen)
{
    return m->ops->atol(m->impl, p, atol, err, errlen);
}

int cd_machine_rhs(double t, const double *y, double *ydot, void *self)
{
    cd_machine *m = self;
    return m->ops->rhs(t, y, ydot, m->impl);
}

int cd_machine_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self)
{
    cd_machine *m = self;
    return m->ops->jac(t, y, ydot, jac, ld, m->impl);
}

int cd_machine_quad(double t, const double *y, double *q, void *self)
{
    cd_machine *m = self;
    return m->ops->quad(t, y, q, m->impl);
}

int cd_machine_check_trip(cd_machine *m, double t, const double *sig, char *why, size_t whylen)
{
    return m->ops->check_trip ? m->ops->check_trip(m->impl, t, sig, why, whylen) : 0;
}

void cd_machine_begin_run(cd_machine *m, const double *y0) { m->ops->begin_run(m->impl, y0); }
double cd_machine_next_event(const cd_machine *m, double t) { return m->ops->next_event(m->impl, t); }
int cd_machine_event(cd_machine *m, double t, const double *y) { return m->ops->event(m->impl, t, y); }
void cd_machine_signals(cd_machine *m, double t, const double *y, double *sig) { m->ops->signals(m->impl, t, y, sig); }
void cd_machine_start_cutting(cd_machine *m, const double *y) { m->ops->start_cutting(m->impl, y); }
double cd_machine_heads_turned(const cd_machine *m, const double *y) { return m->ops->heads_turned(m->impl, y); }
void cd_machine_describe(const cd_machine *m, char *buf, size_t buflen) { m->ops->describe(m->impl, buf, buflen); }
int cd_machine_has_extra_key(const cd_machine *m, const char *key) { return m->ops->has_extra_key(m->impl, key); }
int cd_machine_n_inputs(const cd_machine *m) { return m->ops->n_inputs ? m->ops->n_inputs(m->impl) : 0; }
const cd_input_def *cd_machine_input(const cd_machine *m, int i)
{
    return i >= 0 && i < cd_machine_n_inputs(m) ? m->ops->input(m->impl, i) : NULL;
}
double cd_machine_get_input(const cd_machine *m, int i) { return m->ops->get_input(m->impl, i); }
int cd_machine_set_input(cd_machine *m, int i, double value, double t) { return m->ops->set_input(m->impl, i, value, t); }

void cd_machine_finish_summary(const cd_machine *m, const struct cd_metrics *mt, cd_summary *s)
{
    s->n_extra = 0;
    m->ops->finish_summary(m->impl, mt, s);
}

int cd_summary_add_extra(cd_summary *s, const char *key, double v)
{
    if (s->n_extra >= CD_SUMMARY_MAX_EXTRA)
        return -1;
    snprintf(s->extra[s->n_extra].key, sizeof s->extra[0].key, "%s", key);
    s->extra[s->n_extra].value = v;
    s->n_extra++;
    return 0;
}
