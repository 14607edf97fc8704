"""Pick then DropAbove in simulation over seeded samples of library objects and receptacles.

Each trial (``apps.bench.tamp.run_trial``) places a random graspable object and a receptacle it
fits, sometimes a distractor, then runs the real TAMP core on sim perception; success is the
simulator's ``in`` / ``on`` predicate once the object came to rest. The default suite runs a
small sample; the slow suite the benchmark's 100 trials (acceptance: at least 95 %).
"""

from __future__ import annotations

import pytest

from apps.bench.tamp import GRASPABLE, RECEPTACLES, fits, run_tamp_bench, run_trial, trial_setup


def test_trial_setups_are_seeded_and_only_pair_objects_with_receptacles_they_fit():
    assert trial_setup(3) == trial_setup(3)
    for seed in range(40):
        s = trial_setup(seed)
        assert s.receptacle in RECEPTACLES and s.kind in GRASPABLE
        assert fits(s.kind, s.size, s.receptacle, s.receptacle_size)
    assert not fits("bottle", "medium", "cup", "medium")  # too tall and wide for a cup
    assert fits("glue", "medium", "cup", "medium")


@pytest.mark.parametrize("seed", range(8))
def test_pick_then_drop_above_lands_the_object_in_or_on_the_receptacle(seed):
    result = run_trial(seed)
    assert result.success, f"{result.setup.kind} -> {result.setup.receptacle}: {result.stage} {result.message}"
    assert result.plan_ms < 500


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_pick_and_place_succeeds_in_at_least_95_percent_of_100_seeded_trials():
    report = run_tamp_bench(plan_picks=50, pick_place_trials=100)
    assert report["pick_place_success_rate"] >= 0.95, report
    assert report["plan_median_ms"] < 150, report
