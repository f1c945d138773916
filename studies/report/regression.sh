#!/usr/bin/env bash
# regression: reduced versions of two studies (the 50-Hz start-up to 1.2 s, and machine B's
# steady cut at f = 7 to 3.5 s) whose tables tests/test_reports.c compares with the committed
# tests/reference/ tables: a change that moves a published-versus-simulated figure shows.
. "$(dirname "$0")/common.sh"
"$CUTDRIVE" simulate data/r130/startup.ini --set run.duration_s=1.2 --compare tests/data/regression_targets_startup.ini \
  --report "$OUT/startup" --quiet
"$CUTDRIVE" simulate data/hybrid/steady.ini --set rock.f=7 --set run.duration_s=3.5 --set run.metrics_from_s=2.8 \
  --compare tests/data/regression_targets_hybrid.ini --report "$OUT/hybrid_modes" --quiet
