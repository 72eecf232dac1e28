#!/usr/bin/env bash
# CI test of the Slurm path of `jist bench`: starts a single-node Slurm cluster on this machine
# (munged + slurmctld + slurmd on localhost, private config, ports and state in a temporary
# folder), runs the tiny suite once unsharded, submits it as a 3-shard array through
# tools/slurm/submit.sh (prepare -> array -> merge), waits, and checks that the merged outputs
# equal the unsharded ones in every deterministic field (the tiny suite caps iterations):
# the summary's deterministic digest, trials.csv without the time_* columns, the records
# without their measured times, and the iteration-axis plots byte for byte. Cleans up
# everything it started, whatever happens.
#
#   tests/slurm_bench_test.sh path/to/jist [source dir]
#
# Needs root (slurmd runs jobs as their user) and Debian's slurm-wlm and munge (installed by
# tools/install-deps.sh). JIST_SLURM_TEST_KEEP=1 keeps the temporary folder (logs, outputs).
set -euo pipefail

jist="$(realpath "${1:?usage: slurm_bench_test.sh path/to/jist [source dir]}")"
src="$(realpath "${2:-$(dirname "$0")/..}")"
python=/usr/bin/python3
shards=3
fail() { echo "slurm_bench_test: FAIL: $*" >&2; exit 1; }
step() { echo "slurm_bench_test: $*"; }

[ "$(id -u)" -eq 0 ] || fail "must run as root (slurmd launches the jobs as their user)"
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" > /dev/null ||
    fail "'$tool' not found: install slurm-wlm and munge (tools/install-deps.sh does)"
done
[ -x "$jist" ] || fail "'$jist' is not the jist program"
[ -x "$python" ] || fail "$python not found (python3, installed by tools/install-deps.sh)"

work="$(mktemp -d /tmp/jist-slurm-test.XXXXXX)"
chmod 755 "$work"
mkdir -p "$work"/{munge,munge-key,state,spool,log}
chmod 700 "$work/munge-key"
export SLURM_CONF="$work/slurm.conf"
unset SLURM_JOB_ID SLURM_ARRAY_JOB_ID SLURM_CLUSTER_NAME || true

stop_pidfile() {  # kills the daemon whose pid the file holds (one we started), then waits
  local file="$1" pid
  [ -s "$file" ] || return 0
  pid="$(cat "$file")"
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2> /dev/null || true
}
cleanup() {
  local rc=$?
  if [ -s "$work/state/slurmctld.pid" ]; then
    scancel --quiet --full --user="$(id -un)" 2> /dev/null || true
  fi
  stop_pidfile "$work/state/slurmd.pid"
  stop_pidfile "$work/state/slurmctld.pid"
  stop_pidfile "$work/munge/munged.pid"
  if [ $rc -ne 0 ]; then
    for f in "$work"/log/*.log "$work"/run/logs/*.out; do
      [ -f "$f" ] && { echo "--- $f (last lines)"; tail -n 25 "$f"; }
    done
  fi
  if [ "${JIST_SLURM_TEST_KEEP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Two free TCP ports for slurmctld and slurmd.
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
ports=()
for p in $(seq $((20000 + ($$ % 2000) * 4)) 1 $((20000 + ($$ % 2000) * 4 + 400))); do
  port_free "$p" && ports+=("$p")
  [ ${#ports[@]} -eq 2 ] && break
done
[ ${#ports[@]} -eq 2 ] || fail "no free TCP ports for slurmctld and slurmd"

# 1. munge with a private key and socket.
step "starting munged"
mungekey --create --keyfile="$work/munge-key/munge.key" 2> /dev/null ||
  { dd if=/dev/urandom of="$work/munge-key/munge.key" bs=1024 count=1 2> /dev/null;
    chmod 600 "$work/munge-key/munge.key"; }
munge_socket="$work/munge/munge.socket"
munged --force --key-file="$work/munge-key/munge.key" --socket="$munge_socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
  --seed-file="$work/munge/munged.seed"
for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.1; done
munge --socket="$munge_socket" -n | unmunge --socket="$munge_socket" > /dev/null ||
  fail "munge does not work (see $work/log/munged.log)"

# 2. slurmctld + slurmd for this host only.
host="$(hostname -s)"
cpus="$(nproc)"
cat > "$SLURM_CONF" << EOF
ClusterName=jisttest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
SchedulerParameters=kill_invalid_depend
SlurmctldPidFile=$work/state/slurmctld.pid
SlurmdPidFile=$work/state/slurmd.pid
SlurmdSpoolDir=$work/spool
StateSaveLocation=$work/state
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=jisttest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
step "starting slurmctld and slurmd ($host, $cpus cpus, ports ${ports[*]})"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
state=""
for _ in $(seq 100); do
  state="$(sinfo -h -n "$host" -o %T 2> /dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up idle (state '$state')"

# 3. The reference: the tiny suite in one process.
export JIST_DATA_DIR="${JIST_DATA_DIR:-$src}"
step "unsharded run of the tiny suite"
"$jist" bench --suite tiny --cache-dir "$work/cache-single" --out "$work/single" --threads 2 \
  --quiet > "$work/single.txt"

# 4. The same suite as a Slurm array of $shards shards (its own roadmap cache: the prepare job
#    builds it), then the merge job.
step "submitting $shards shards"
"$src/tools/slurm/submit.sh" --out "$work/run" --shards "$shards" --cpus 1 --jist "$jist" \
  -- --suite tiny
# shellcheck disable=SC1091
source "$work/run/jobs.txt"  # prepare= array= merge=
job_states() { scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' '; }
unfinished() {  # true while a job is pending or running
  local id info
  for id in "$prepare" "$array" "$merge"; do
    info="$(scontrol -o show job "$id" 2> /dev/null || true)"
    [[ "$info" =~ JobState=(PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUED|RESIZING) ]] &&
      return 0
  done
  return 1
}
deadline=$((SECONDS + 300))
while unfinished; do
  for id in "$prepare" "$array" "$merge"; do
    info="$(scontrol -o show job "$id" 2> /dev/null || true)"
    if [[ "$info" =~ JobState=(FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL) ]] ||
       [[ "$info" == *DependencyNeverSatisfied* ]]; then
      fail "job $id did not complete: $(job_states "$id")"
    fi
  done
  [ $SECONDS -lt $deadline ] || fail "the jobs did not finish within 5 minutes"
  sleep 0.5
done
for id in "$prepare" "$merge"; do
  [ "$(job_states "$id")" = " 1 JobState=COMPLETED" ] || fail "job $id: $(job_states "$id")"
done
[ "$(job_states "$array")" = " $shards JobState=COMPLETED" ] ||
  fail "array job $array: $(job_states "$array")"
step "all jobs completed"

# 5. Merged == unsharded in every deterministic field.
for i in $(seq 0 $((shards - 1))); do
  [ -s "$work/run/shards/$i/records.json" ] || fail "shard $i wrote no records"
done
"$python" - "$work/single" "$work/run/merged" "$shards" << 'EOF'
import csv, json, sys
single, merged, shards = sys.argv[1], sys.argv[2], int(sys.argv[3])

def fail(message):
    sys.exit("slurm_bench_test: FAIL: " + message)

def deterministic_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if not name.startswith("time_")]
    return [[row[i] for i in keep] for row in rows]

def records(path):
    with open(path) as f:
        data = json.load(f)
    for r in data["records"]:
        for key in [k for k in r if k.startswith("time_")]:
            del r[key]
        for h in r["history"]:
            del h["time"]
    return data

a, b = deterministic_csv(single + "/trials.csv"), deterministic_csv(merged + "/trials.csv")
if a != b:
    for ra, rb in zip(a, b):
        if ra != rb:
            fail("trials.csv differs:\n  unsharded %s\n  merged    %s" % (ra, rb))
    fail("trials.csv: %d rows unsharded, %d merged" % (len(a), len(b)))
if len(a) < 2:
    fail("trials.csv has no trials")
ra, rb = records(single + "/records.json"), records(merged + "/records.json")
if ra["fingerprint"] != rb["fingerprint"] or ra["suite"] != rb["suite"]:
    fail("the merged suite differs from the unsharded one")
if ra["records"] != rb["records"]:
    fail("records.json differs in a deterministic field")
if len(rb["runs"]) != shards or sorted(r["shard"] for r in rb["runs"]) != list(range(shards)):
    fail("merged records name %s runs, expected shards 0..%d" % (len(rb["runs"]), shards - 1))
sa = json.load(open(single + "/summary.json"))
sb = json.load(open(merged + "/summary.json"))
if sa["deterministic_digest"] != sb["deterministic_digest"]:
    fail("digests differ: %s vs %s" % (sa["deterministic_digest"], sb["deterministic_digest"]))
solved = sum(1 for r in rb["records"] if r["solved"])
if solved == 0:
    fail("no trial was solved: the comparison would be vacuous")
for name in ("success_rate.png", "cost.png"):
    if open(single + "/plots/" + name, "rb").read() != open(merged + "/plots/" + name, "rb").read():
        fail("plots/%s differs" % name)
print("slurm_bench_test: %d records (%d solved) identical, digest %s"
      % (len(rb["records"]), solved, sb["deterministic_digest"]))
EOF
for f in "$work"/single/ompl/*.log; do
  [ -s "$work/run/merged/ompl/$(basename "$f")" ] || fail "merged ompl/$(basename "$f") missing"
done
step "PASS: $shards Slurm shards merged equal the unsharded run"
