/* sk_events.c -- event counters and peaks (see sk_events.h). */
#include "sk_events.h"

#include <string.h>

#define COUNT_MAX 2147483647.0   /* an Integer variable: the counter stops there */

static int eval(sk_instance *s, const sk_function *f, double *out)
{
    const sk_model *m = s->m;
    s->arg[0] = s->v;                                  /* x */
    s->arg[1] = s->v + 2 * m->nx;                      /* u */
    s->arg[2] = s->v + 2 * m->nx + m->nu;              /* p */
    s->res[0] = out;
    return f->eval(s->arg, s->res, s->iw, s->w, 0);
}

/* Count and keep the peaks of one sample: e the rows of events, gated those of events_gated
 * (NULL: not evaluated, only allowed when no gate is on). */
static void apply(sk_instance *s, int first, const double *e, const double *gated)
{
    const sk_model *m = s->m;
    int on[SK_EVENTS_MAX];
    int i;
    s->n_ev_samples++;
    for (i = 0; i < m->nev_flags; i++) on[i] = e[i] > 0.5;
    for (i = 0; i < m->nev_flags; i++) {
        double *count = s->v + m->ev_count_offset[i], *prev = s->v + m->ev_prev_offset[i];
        if (!first && on[i] && !(*prev > 0.5) && *count < COUNT_MAX) *count += 1.0;
        *prev = on[i] ? 1.0 : 0.0;
    }
    for (i = 0; i < m->nev_peaks; i++) {
        int gate = m->ev_peak_gate[i];
        double q, *peak = s->v + m->ev_peak_offset[i];
        if (gate >= 0) {
            if (!on[gate] || !gated) continue;
            q = gated[m->ev_peak_row[i]];
        } else {
            q = e[m->ev_peak_row[i]];
        }
        if (q > *peak) *peak = q;                      /* NaN never raises a peak */
    }
}

int sk_events_sample(sk_instance *s, int first)
{
    const sk_model *m = s->m;
    double e[SK_EVENTS_MAX], gated[SK_EVENTS_MAX];
    int i, any_gate = 0, have_gated = 0;
    if (m->nev_flags <= 0) return 0;
    if (eval(s, &m->events, e)) return 1;
    for (i = 0; i < m->nev_peaks; i++)
        if (m->ev_peak_gate[i] >= 0 && e[m->ev_peak_gate[i]] > 0.5) any_gate = 1;
    if (any_gate && m->events_gated.eval) {
        if (eval(s, &m->events_gated, gated)) return 1;
        have_gated = 1;
    }
    apply(s, first, e, have_gated ? gated : NULL);
    return 0;
}

int sk_events_sample_y(sk_instance *s, const double *y)
{
    const sk_model *m = s->m;
    double r[2 * SK_EVENTS_MAX];
    int i, n_e = m->nev_flags;
    if (m->nev_flags <= 0) return 0;
    if (!m->events_y.eval) return 1;
    s->arg[0] = y;
    s->res[0] = r;
    if (m->events_y.eval(s->arg, s->res, s->iw, s->w, 0)) return 1;
    for (i = 0; i < m->nev_peaks; i++)
        if (m->ev_peak_gate[i] < 0) n_e++;          /* events' rows: flags, ungated peaks */
    s->n_ev_from_y++;
    apply(s, 0, r, r + n_e);
    return 0;
}

void sk_events_save(const sk_instance *s, double *buf)
{
    const sk_model *m = s->m;
    if (m->nev_flags > 0)
        memcpy(buf, s->v + m->ev_block, (size_t)m->ev_nblock * sizeof(double));
}

void sk_events_restore(sk_instance *s, const double *buf)
{
    const sk_model *m = s->m;
    if (m->nev_flags > 0)
        memcpy(s->v + m->ev_block, buf, (size_t)m->ev_nblock * sizeof(double));
}
