#!/usr/bin/env bash
# `jist plan --bench-seed --paper-goal-test` replays a trial of `jist bench` as a plan file:
# under the same iteration cap, the plan's cost equals the benchmark's record of that trial to
# the last digit; seeded with the clutter seed instead, the same problem gives another search.
# `jist run --bench-seed` replays a trial of `jist bench --follow-up --execute` the same way:
# the same plan's cost and the executor's same verdict.
#
#   tests/bench_replay_test.sh path/to/jist work-dir
set -euo pipefail

jist="$(realpath "${1:?usage: bench_replay_test.sh path/to/jist work-dir}")"
work="${2:?usage: bench_replay_test.sh path/to/jist work-dir}"
python=/usr/bin/python3
fail() { echo "bench_replay_test: FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
common=(--roadmap-vertices 2500 --cache-dir "$work/cache")
seed=3
its=1500
"$jist" bench --suite paper --setups pick_iiwa14_reflex_shelf --planners jist --trials 1 \
  --seed-base "$seed" --iterations "$its" --no-plots --quiet "${common[@]}" --out "$work/bench" \
  > /dev/null
replay() {
  "$jist" plan --robot iiwa14 --gripper reflex --scene shelf --seed "$seed" --set kappa=20 \
    --iterations "$its" --time 0 "${common[@]}" "$@" > /dev/null
}
replay --paper-goal-test --bench-seed --out "$work/replay.json"
"$jist" bench --suite paper --setups pick_iiwa14_reflex_shelf --planners jist --trials 1 \
  --seed-base "$seed" --iterations "$its" --follow-up --execute --no-plots --quiet \
  "${common[@]}" --out "$work/bench_exec" > "$work/bench_exec.txt"
"$jist" run --robot iiwa14 --gripper reflex --scene shelf --seed "$seed" --bench-seed \
  --set kappa=20 --iterations "$its" --time 100 "${common[@]}" --json "$work/run.json" \
  > /dev/null || true  # exit status 1 when the execution fails: compared below
replay --paper-goal-test --out "$work/own_seed.json"

"$python" - "$work" <<'PY' || fail "see above"
import csv, json, sys
work = sys.argv[1]
row = next(csv.DictReader(open(f"{work}/bench/trials.csv")))
replay = json.load(open(f"{work}/replay.json"))
own = json.load(open(f"{work}/own_seed.json"))
assert row["solved"] == "1", f"the bench trial is unsolved: {row['message']}"
bench_cost = float(row["cost"])
print(f"bench cost {bench_cost!r}, replay {replay['cost']!r}, own seed {own['cost']!r}")
assert replay["cost"] == bench_cost, "the replay's cost differs from the bench trial's"
assert int(row["goals"]) == len(replay["goals"]), "another goal set"
assert own["cost"] != bench_cost, "the clutter seed as planner seed gave the same search"
exec_row = next(csv.DictReader(open(f"{work}/bench_exec/trials.csv")))
run = json.load(open(f"{work}/run.json"))
assert exec_row["solved"] == "1", f"the executed bench trial is unsolved: {exec_row['message']}"
print(f"bench --execute cost {float(exec_row['cost'])!r} verdict {exec_row['execution']}, "
      f"run cost {run['plan']['cost']!r} success {run['success']}")
assert run["plan"]["cost"] == float(exec_row["cost"]), "jist run planned another path"
assert run["success"] == (exec_row["execution"] == "success"), "another verdict"
# The same run's margins: the record's slip and turn are the report's (to 1e-9: the two
# simulations agree to about 1e-11 m, not to the bit).
if exec_row["execution"] == "success":
    print(f"bench slip {exec_row['hold_slip']}, run slip {run['execution']['slip']!r}")
    assert abs(float(exec_row["hold_slip"]) - run["execution"]["slip"]) < 1e-9, "another slip"
    assert abs(float(exec_row["hold_turn"]) - run["execution"]["hold_rotation"]) < 1e-9, \
        "another turn"
    assert exec_row["place_error"] == "", "a pick with a placement error"
    table = open(f"{work}/bench_exec.txt").read()
    slip_mm = f"slip {1000 * float(exec_row['hold_slip']):.1f} mm"
    assert "largest margin" in table and slip_mm in table, f"no '{slip_mm}' in:\n{table}"
PY
echo "bench_replay_test: OK"
