#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The CTest test slurm.TheDocumentedArrayAndMergeMatchASerialRun: docs/benchmark.md's Slurm job
# array and merge, taken from the markdown itself, run on a one-node Slurm cluster this script
# starts (munged, slurmctld, slurmd, every file of theirs under WORK_DIR), on a small copy of the
# tracking benchmark. Checks:
#   a. the merged report is byte for byte that of a serial `glidetrack benchmark` run (run.json
#      aside), and each task and the merge ran on the CPUs Slurm gave them;
#   b. a merge with a shard directory missing, or without its shard.json, exits 2 naming it;
#   c. a shard of another seed, split or benchmark file is refused (exit 2);
#   d. a failed task: an afterok merge without --kill-on-invalid-dep stays pending for ever, the
#      documented one is cancelled, and rerunning the failed task as documented recovers the
#      report;
#   e. --threads 0 in a one-CPU job counts the node's cores, not the job's.
# Exit 77, which CTest reports as skipped, when not root or Slurm or munge is not installed
# (scripts/setup.sh installs them). The daemons are stopped on every exit.
# Usage: run_slurm_test.sh GLIDETRACK SOURCE_DIR WORK_DIR
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 GLIDETRACK SOURCE_DIR WORK_DIR" >&2
  exit 2
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm check: skipped: it starts slurmctld, slurmd and munged, which needs root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "slurm check: skipped: $tool is not installed (scripts/setup.sh installs slurm-wlm and munge)"
    exit 77
  fi
done
glidetrack=$(realpath "$1")
source_dir=$(realpath "$2")
case "$3" in
  "" | / ) echo "slurm check: refusing WORK_DIR '$3'" >&2; exit 2 ;;
esac
mkdir -p "$3"
work=$(realpath "$3")
rm -rf "${work:?}"/*
doc="$source_dir/docs/benchmark.md"
shards=4                      # the array's size in place of the docs' 100
cases=8                       # the test split's cases in place of 500
cpus=$(nproc)
host=$(hostname -s)
t0=$(date +%s)

fail() {
  echo "slurm check: FAILED: $*" >&2
  exit 1
}
log() { echo "slurm check: [$(($(date +%s) - t0)) s] $*"; }

# wait_for SECONDS WHAT COMMAND...: run COMMAND every 0.2 s until it succeeds, or fail naming WHAT.
wait_for() {
  local limit=$1 what=$2
  shift 2
  local end=$(($(date +%s) + limit))
  until "$@" >/dev/null 2>&1; do
    if [ "$(date +%s)" -ge "$end" ]; then
      fail "gave up after ${limit} s waiting for $what"
    fi
    sleep 0.2
  done
}

# ---- daemons ---------------------------------------------------------------------------------
munge_dir="$work/munge"
socket="$munge_dir/munge.socket.2"
if [ ${#socket} -gt 100 ]; then
  fail "WORK_DIR $work is too long for munged's socket path (${#socket} > 100 characters)"
fi
ctld_pid="" slurmd_pid="" watchdog=""

stop_daemons() {
  set +e
  if [ -n "$ctld_pid" ] && kill -0 "$ctld_pid" 2>/dev/null; then
    timeout 10 scancel --quiet --user=root 2>/dev/null
    local end=$(($(date +%s) + 20))
    while [ -n "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && [ "$(date +%s)" -lt "$end" ]; do sleep 0.2; done
  fi
  local pid
  for pid in $slurmd_pid $ctld_pid; do
    kill -TERM "$pid" 2>/dev/null
  done
  for pid in $slurmd_pid $ctld_pid; do
    local end=$(($(date +%s) + 15))
    while kill -0 "$pid" 2>/dev/null && [ "$(date +%s)" -lt "$end" ]; do sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ -f "$munge_dir/munged.pid" ]; then
    pid=$(cat "$munge_dir/munged.pid")
    kill -TERM "$pid" 2>/dev/null
    local end=$(($(date +%s) + 10))
    while kill -0 "$pid" 2>/dev/null && [ "$(date +%s)" -lt "$end" ]; do sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  fi
}
on_exit() {
  local rc=$?
  stop_daemons
  [ -n "$watchdog" ] && kill $(pgrep -P "$watchdog") "$watchdog" 2>/dev/null
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$work/slurmctld.log" "$work/slurmd.log" "$munge_dir/munged.log"; do
      [ -f "$f" ] && { echo "---- last lines of $f"; tail -n 20 "$f"; }
    done
  fi
  exit "$rc"
}
trap on_exit EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
# Stop well inside the CTest TIMEOUT (300 s), whose kill would leave the daemons running.
(sleep 240 && echo "slurm check: FAILED: still running after 240 s" >&2 && kill -TERM $$) &
watchdog=$!

# munged with its own key, socket, pid, seed and log files, all under WORK_DIR.
mkdir -p "$munge_dir"
chmod 755 "$munge_dir"
if command -v mungekey >/dev/null 2>&1; then
  mungekey --create --keyfile="$munge_dir/munge.key"
else
  dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
fi
chmod 400 "$munge_dir/munge.key"
# --force: WORK_DIR's parents may be writable by others (a build tree under /tmp).
munged --force --socket="$socket" --key-file="$munge_dir/munge.key" --pid-file="$munge_dir/munged.pid" \
  --seed-file="$munge_dir/munged.seed" --log-file="$munge_dir/munged.log" ||
  fail "munged did not start"
wait_for 10 "munged's socket $socket" test -S "$socket"

# Two free TCP ports for slurmctld and slurmd, so the test does not take 6817/6818 from a real cluster.
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')

mkdir -p "$work/state" "$work/spool"
export SLURM_CONF="$work/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# One node, no accounting, no cgroups: written by tests/slurm/run_slurm_test.sh.
ClusterName=glidetrack-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
ctld_pid=$!
slurmd -D -f "$SLURM_CONF" -N "$host" >"$work/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() { [ "$(timeout 5 sinfo -h -n "$host" -o %t)" = idle ]; }
wait_for 60 "node $host to be idle in sinfo (slurmctld.log, slurmd.log in $work)" node_idle
log "one-node cluster up: $host, $cpus CPUs"

# ---- the recipe, from the docs ---------------------------------------------------------------
# The sh blocks after "**A Slurm job array**": the batch script, the submission and the rerun of
# a failed task (indented in a list item).
extract() {
  awk -v want="$1" '
    /^\*\*A Slurm job array\*\*/ { found = 1; next }
    found && /^ *```sh$/ { block++; inside = 1; indent = index($0, "`") - 1; next }
    found && inside && /^ *```$/ { inside = 0; if (block == want) exit; next }
    found && inside && block == want { print substr($0, indent + 1) }' "$doc"
}
sbatch_doc=$(extract 1)
submit_doc=$(extract 2)
rerun_doc=$(extract 3)
[ -n "$sbatch_doc" ] && [ -n "$submit_doc" ] && [ -n "$rerun_doc" ] || fail "no Slurm job array recipe found in $doc"

# replace TEXT FROM TO: TEXT with FROM, which must occur, replaced by TO; so a change to the
# recipe that the test does not know fails here instead of running something else.
replace() {
  local text=$1 from=$2 to=$3
  case "$text" in
    *"$from"*) ;;
    *) fail "docs/benchmark.md's Slurm recipe no longer holds '$from'; update $0" ;;
  esac
  printf '%s\n' "${text//"$from"/"$to"}"
}
# The docs' 100 shards and 4 CPUs, scaled to this node: the only changes to the recipe.
scale() {
  local text
  text=$(replace "$1" "1-100" "1-$shards")
  text=$(replace "$text" "/100 " "/$shards ")
  replace "$text" "--cpus-per-task=4" "--cpus-per-task=$cpus"
}
sbatch_script=$(scale "$sbatch_doc")
sbatch_nocpus=$(printf '%s\n' "$sbatch_script" | grep -v -- '^#SBATCH --cpus-per-task=')
submit_script=$(replace "$submit_doc" "--cpus-per-task=4" "--cpus-per-task=$cpus")
# The rerun of a failed task: the docs' task 7 is this test's task 2.
rerun_script=$(replace "$rerun_doc" "--array=7 " "--array=2 ")
rerun_script=$(replace "$rerun_script" "--cpus-per-task=4" "--cpus-per-task=$cpus")
case "$submit_script" in
  *"sbatch --parsable shards.sbatch"*"--dependency=afterok:\${jobid} --kill-on-invalid-dep=yes"*) ;;
  *) fail "docs/benchmark.md's submission is not 'jobid=\$(sbatch --parsable shards.sbatch)' then an afterok merge with --kill-on-invalid-dep=yes; update $0" ;;
esac
[ "$sbatch_nocpus" != "$sbatch_script" ] || fail "the recipe's batch script has no #SBATCH --cpus-per-task line"

# `glidetrack` on PATH, as the recipe calls it: the binary under test; with GLIDETRACK_FAIL_TASK
# set, the array task of that id is given an option that does not exist, so it fails.
mkdir -p "$work/bin"
cat >"$work/bin/glidetrack" <<EOF
#!/bin/sh
if [ -n "\${GLIDETRACK_FAIL_TASK:-}" ] && [ "\${GLIDETRACK_FAIL_TASK}" = "\${SLURM_ARRAY_TASK_ID:-}" ]; then
  exec "$glidetrack" "\$@" --no-such-option
fi
exec "$glidetrack" "\$@"
EOF
chmod +x "$work/bin/glidetrack"
export PATH="$work/bin:$PATH"
unset GLIDETRACK_FAIL_TASK

# The recipe's tracking.yaml: the shipped benchmark with splits of 8 short cases.
small_benchmark() {
  sed -e "s#\.\./#$source_dir/config/#g" -e 's/duration: 600\.0/duration: 60.0/' \
    -e 's/duration: 420\.0/duration: 40.0/' -e "s/cases: 500/cases: $cases/" -e "s/cases: 250/cases: $cases/" \
    "$source_dir/config/benchmarks/tracking.yaml" >"$1"
  [ "$(grep -c "cases: $cases}" "$1")" -eq 2 ] || fail "could not shorten config/benchmarks/tracking.yaml's splits"
}

# submit DIR: the recipe's submission in DIR, run by bash -e; prints the array's and the merge's job ids.
submit() {
  local out
  out=$(cd "$1" && timeout 60 bash -euo pipefail -c "$submit_script"$'\necho "array ${jobid}"') ||
    fail "the recipe's submission failed in $1: $out"
  array_id=$(printf '%s\n' "$out" | sed -n 's/^array \([0-9]*\)$/\1/p')
  merge_id=$(printf '%s\n' "$out" | sed -n 's/^Submitted batch job \([0-9]*\)$/\1/p')
  [ -n "$array_id" ] && [ -n "$merge_id" ] || fail "no job ids in the submission's output: $out"
}
job_field() { timeout 10 scontrol show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1; }
# The states of a job's tasks (an array: one line per task), e.g. COMPLETED.
job_states() { timeout 10 squeue -h -r -t all -j "$1" -o %T; }
job_done() { ! job_states "$1" | grep -qE 'PENDING|CONFIGURING|RUNNING|COMPLETING'; }
array_done() { [ "$(job_states "$1" | grep -cE 'COMPLETED|FAILED')" -eq "$shards" ] && job_done "$1"; }
threads_of() { sed -n 's/^  "threads": \([0-9]*\),$/\1/p' "$1/run.json"; }

# ---- a. the recipe as written, against a serial run --------------------------------------------
run="$work/array"
mkdir -p "$run"
small_benchmark "$run/tracking.yaml"
printf '%s\n' "$sbatch_script" >"$run/shards.sbatch"
submit "$run"
log "a: submitted array $array_id ($shards tasks) and merge $merge_id"
(cd "$run" && timeout 120 glidetrack benchmark tracking.yaml --split test --threads "$cpus" --quiet --out serial) ||
  fail "the serial run failed"
log "a: serial run done"
wait_for 180 "the array $array_id and the merge $merge_id to finish" job_done "$merge_id"
[ "$(job_states "$array_id" | grep -c COMPLETED)" -eq "$shards" ] ||
  fail "not every task of $array_id completed: $(job_states "$array_id" | tr '\n' ' ')"
[ "$(job_field "$merge_id" JobState)" = COMPLETED ] ||
  fail "the merge $merge_id did not complete: $(timeout 10 scontrol show job "$merge_id")"
[ -f "$run/out/bench_test/summary.md" ] || fail "the merge wrote no out/bench_test/summary.md"
diff -r -x run.json "$run/serial" "$run/out/bench_test" ||
  fail "the merged report differs from the serial run's"
files=$(cd "$run/serial" && find . -type f ! -name run.json | wc -l)
for i in $(seq 1 "$shards"); do
  [ "$(threads_of "$run/out/shards/$i")" = "$cpus" ] ||
    fail "task $i ran $(threads_of "$run/out/shards/$i") threads, not its $cpus CPUs"
done
[ "$(threads_of "$run/out/bench_test")" = "$cpus" ] ||
  fail "the merge ran $(threads_of "$run/out/bench_test") threads, not its $cpus CPUs"
log "a: the merged report is the serial run's, $files files byte for byte (run.json aside)"

# ---- b. a shard missing ------------------------------------------------------------------------
# merge_refused WHAT EXPECT OUT SHARD_DIR...: benchmark-merge of the shard directories (relative
# to $run) must exit 2 with EXPECT in its message and write no report to OUT.
merge_refused() {
  local what=$1 expect=$2 out=$3
  shift 3
  set +e
  err=$(cd "$run" && timeout 60 glidetrack benchmark-merge "$@" --quiet --out "$out" 2>&1)
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$what exited $rc, not 2: $err"
  case "$err" in
    *"$expect"*) ;;
    *) fail "$what was refused without saying '$expect': $err" ;;
  esac
  [ ! -e "$run/$out/summary.md" ] || fail "$what wrote a report"
}
merge_refused "b: a merge without shard 3" "expected all $shards shards, shard 3/$shards is missing" missing \
  out/shards/1 out/shards/2 out/shards/4
log "b: without shard 3 the merge exits 2: $err"
# A task stopped mid-run leaves its directory without a shard.json.
rm -rf "$run/stopped"
mkdir -p "$run/stopped/3"
cp -r "$run/out/shards/1" "$run/out/shards/2" "$run/out/shards/4" "$run/stopped/"
merge_refused "b: a merge with shard 3's directory empty" \
  "stopped/3/shard.json: (top level): expected a shard file, got a path that does not exist" missing \
  stopped/1 stopped/2 stopped/3 stopped/4
log "b: with shard 3's directory empty the merge exits 2: $err"

# ---- c. a shard of another seed, split or benchmark file ----------------------------------------
sed 's/heading_error: 1\.0 /heading_error: 0.9 /' "$run/tracking.yaml" >"$run/other.yaml"
! cmp -s "$run/tracking.yaml" "$run/other.yaml" || fail "c: could not make another benchmark file"
foreign() {
  local name=$1 expect=$2
  shift 2
  rm -rf "$run/foreign"
  mkdir -p "$run/foreign"
  cp -r "$run/out/shards/1" "$run/out/shards/2" "$run/out/shards/4" "$run/foreign/"
  (cd "$run" && timeout 60 glidetrack benchmark "$@" --shard "3/$shards" --threads 1 --quiet --out foreign/3) ||
    fail "c: the shard of $name failed"
  merge_refused "c: a merge with a shard of $name" "$expect" foreign_merged foreign/1 foreign/2 foreign/3 foreign/4
  log "c: a shard of $name is refused: $err"
}
foreign "another seed" "expected the seed 2002" tracking.yaml --split test --seed 77
foreign "the train split" "expected the split test" tracking.yaml --split train
foreign "another benchmark file" "expected the same benchmark file" other.yaml --split test

# ---- e. --threads 0 in a job of one CPU ----------------------------------------------------------
threads0=$(cd "$run" && timeout 120 sbatch --parsable --cpus-per-task=1 \
  --wrap "glidetrack benchmark tracking.yaml --split test --shard 1/$shards --threads 0 --quiet --out threads0")
wait_for 120 "the --threads 0 job $threads0" job_done "$threads0"
[ "$(job_field "$threads0" JobState)" = COMPLETED ] || fail "e: the --threads 0 job failed"
[ "$(threads_of "$run/threads0")" = "$(getconf _NPROCESSORS_ONLN)" ] ||
  fail "e: --threads 0 in a one-CPU job ran $(threads_of "$run/threads0") threads, not the node's $(getconf _NPROCESSORS_ONLN)"
log "e: --threads 0 in a one-CPU job ran $(threads_of "$run/threads0") threads, the node's cores"

# ---- d. a failed task ----------------------------------------------------------------------------
run="$work/failed"
mkdir -p "$run"
small_benchmark "$run/tracking.yaml"
# The batch script without its --cpus-per-task line: ${SLURM_CPUS_PER_TASK:-1} is then 1.
printf '%s\n' "$sbatch_nocpus" >"$run/shards.sbatch"
export GLIDETRACK_FAIL_TASK=2
submit "$run"
unset GLIDETRACK_FAIL_TASK
# The same merge without --kill-on-invalid-dep, on the same array.
merge_line=$(printf '%s\n' "$submit_script" | sed -n '/--dependency=afterok/,$p' | sed 's/ --kill-on-invalid-dep=yes//')
pending_id=$(cd "$run" && jobid=$array_id timeout 60 bash -euo pipefail -c "${merge_line/sbatch /sbatch --parsable }") ||
  fail "d: could not submit the merge without --kill-on-invalid-dep"
log "d: submitted array $array_id with task 2 failing, merge $merge_id and merge $pending_id without --kill-on-invalid-dep"
wait_for 120 "the array $array_id to finish" array_done "$array_id"
[ "$(job_states "${array_id}_2")" = FAILED ] || fail "d: task 2 did not fail: $(job_states "${array_id}_2")"
[ "$(job_states "$array_id" | grep -c COMPLETED)" -eq $((shards - 1)) ] || fail "d: tasks other than 2 failed"
merge_cancelled() { [ "$(job_field "$merge_id" JobState)" = CANCELLED ]; }
wait_for 60 "the merge $merge_id to be cancelled" merge_cancelled
[ "$(job_field "$merge_id" Reason)" = DependencyNeverSatisfied ] ||
  fail "d: the merge was cancelled for $(job_field "$merge_id" Reason)"
[ ! -e "$run/out/bench_test" ] || fail "d: a merge ran after a failed task"
# Without the option the merge still waits, and would for ever; 5 s past the cancellation.
sleep 5
[ "$(job_field "$pending_id" JobState)" = PENDING ] && [ "$(job_field "$pending_id" Reason)" = DependencyNeverSatisfied ] ||
  fail "d: the merge without --kill-on-invalid-dep is $(job_field "$pending_id" JobState) ($(job_field "$pending_id" Reason))"
log "d: after the failed task the merge $merge_id is CANCELLED (DependencyNeverSatisfied); $pending_id, without --kill-on-invalid-dep, is still PENDING (DependencyNeverSatisfied)"
timeout 10 scancel "$pending_id"
for i in 1 3 4; do
  [ "$(threads_of "$run/out/shards/$i")" = 1 ] || fail "d: task $i ran $(threads_of "$run/out/shards/$i") threads without --cpus-per-task, not 1"
done
# The docs' recovery: rerun the failed task alone, then the merge after it.
recover=$(cd "$run" && timeout 60 bash -euo pipefail -c "$rerun_script"$'\necho "array ${jobid}"') ||
  fail "d: the rerun of task 2 and the merge could not be submitted: $recover"
rerun_id=$(printf '%s\n' "$recover" | sed -n 's/^array \([0-9]*\)$/\1/p')
merge_id=$(printf '%s\n' "$recover" | sed -n 's/^Submitted batch job \([0-9]*\)$/\1/p')
wait_for 180 "the rerun $rerun_id and the merge $merge_id to finish" job_done "$merge_id"
[ "$(job_field "$merge_id" JobState)" = COMPLETED ] || fail "d: the merge after the rerun did not complete"
diff -r -x run.json "$work/array/serial" "$run/out/bench_test" ||
  fail "d: the report after rerunning task 2 differs from the serial run's"
log "d: rerunning task 2 alone and merging again gives the serial run's report"

log "passed"
