#!/usr/bin/env bash
# End-to-end test of the SLURM profile on a single-node cluster set up on this machine.
#
#   sudo bash scripts/slurm_smoke.sh            (root: it installs and starts slurm + munge)
#
# 1. Installs slurm-wlm and munge from the distribution (Debian/Ubuntu) if missing, writes a
#    one-node slurm.conf without accounting (the case that used to hang), with memory
#    enforced by cgroups where the kernel's memory controller can be used, starts munged,
#    slurmctld and slurmd unless they run already.
# 2. Runs the quick config locally (-j2) and through profiles/slurm, and compares every
#    result file by value (benchmarks/compare_results.py; run times excepted). While the
#    SLURM run goes, samples every job's cgroup peak memory, reported against the job's
#    request.
# 3. With memory enforced: a job given less memory than it uses is killed, and the run
#    fails naming OUT_OF_MEMORY; the file is then made again.
# 4. Recomputes the training ensemble's first chunk through the profile, cancels its SLURM
#    job once it runs, and checks that the retry completes with the same values.
# 5. Writes the wall times, the job counts and the memory margins as a benchmark record
#    (benchmarks/provenance.py), stops the daemons it started, and removes the packages it
#    installed (SMOKE_KEEP_PACKAGES=1 keeps them): with SLURM's client installed and no
#    controller answering, every Snakemake start waits about 9 s, because the SLURM
#    executor plugin runs `scontrol show config` when it is imported.
set -euo pipefail
checkout=$(cd "$(dirname "$0")/.." && pwd)
work=${SMOKE_DIR:-$(mktemp -d /tmp/slurm_smoke.XXXX)}
started=()
installed=0
cleanup() {
  for d in "${started[@]:-}"; do [[ -n $d ]] && pkill -x "$d" || true; done
  if (( installed )) && [[ ${SMOKE_KEEP_PACKAGES:-0} != 1 ]]; then
    DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq 'slurm*' munge libmunge2 >/dev/null || true
    DEBIAN_FRONTEND=noninteractive apt-get autoremove -y -qq >/dev/null || true
  fi
}
trap cleanup EXIT

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge
  installed=1
fi
host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) * 8 / 10 ))
# memory enforced by cgroups where the kernel's memory controller can be used (cgroup v1's
# memory hierarchy, or v2 with the memory controller), else processes tracked without
tracking=$'ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none'
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge
if [[ -e /sys/fs/cgroup/memory/memory.limit_in_bytes ]] \
  || grep -qw memory /sys/fs/cgroup/cgroup.controllers 2>/dev/null; then
  tracking=$'ProctrackType=proctrack/cgroup\nTaskPlugin=task/cgroup'
fi
if ! pgrep -x munged >/dev/null; then
  [[ -s /etc/munge/munge.key ]] || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
  chown munge:munge /etc/munge/munge.key /run/munge; chmod 400 /etc/munge/munge.key
  munged --force; started+=(munged)
fi
if ! pgrep -x slurmctld >/dev/null; then
  cat > /etc/slurm/slurm.conf <<CONF
ClusterName=smoke
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
$tracking
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=3600
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ReturnToService=2
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=smoke Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  cat > /etc/slurm/cgroup.conf <<CONF
CgroupPlugin=autodetect
ConstrainCores=yes
ConstrainRAMSpace=yes
ConstrainSwapSpace=yes
AllowedSwapSpace=0
CONF
  slurmctld; started+=(slurmctld); sleep 2
  slurmd; started+=(slurmd); sleep 3
fi
sinfo
partition=$(sinfo -h -o %P | head -1 | tr -d '*')
copy() {  # the tracked files of the checkout, with their modification times
  mkdir -p "$1"
  git -C "$checkout" ls-files -z | (cd "$checkout" && xargs -0 cp --parents -p -t "$1")
}
slurm_args=(--workflow-profile profiles/slurm --slurm-no-account --configfile config/quick.yaml
            --default-resources "slurm_partition=$partition" mem_mb=1000 runtime=5 cpus_per_task=1)

enforced=0
scontrol show config | grep -Eq 'ConstrainRAMSpace *= *yes' && enforced=1
echo "memory enforced by cgroups: $( ((enforced)) && echo yes || echo no)"
sample_peaks() {  # every job cgroup's peak memory (MB), until stopped: "jobid MB" lines
  declare -A peak
  trap 'for j in "${!peak[@]}"; do echo "$j ${peak[$j]}"; done; exit 0' TERM
  while :; do
    for f in /sys/fs/cgroup/memory/slurm*/uid_*/job_*/memory.max_usage_in_bytes \
             /sys/fs/cgroup/system.slice/slurmstepd.scope/job_*/memory.peak; do
      [[ -r $f ]] || continue
      j=${f%/*}; j=${j##*job_}; v=$(( $(cat "$f" 2>/dev/null || echo 0) / 1048576 ))
      (( v > ${peak[$j]:-0} )) && peak[$j]=$v
    done
    sleep 0.2
  done
}

# SMOKE_PAIRS local and SLURM runs, alternating (the machine's speed drifts), each pair in
# fresh copies; the checks below use the last pair
local_s=(); slurm_s=()
for pair in $(seq "${SMOKE_PAIRS:-1}"); do
  rm -rf "$work/local" "$work/slurm"; copy "$work/local"; copy "$work/slurm"
  t0=$(date +%s)
  (cd "$work/local" && snakemake -j2 --configfile config/quick.yaml > "$work/local.log" 2>&1); t1=$(date +%s)
  sample_peaks > "$work/peaks.txt" & sampler=$!
  (cd "$work/slurm" && snakemake "${slurm_args[@]}" > "$work/slurm.log" 2>&1); t2=$(date +%s)
  kill -TERM "$sampler"; wait "$sampler" || true
  local_s+=($((t1 - t0))); slurm_s+=($((t2 - t1)))
  jobs=$(grep -c "has been submitted with SLURM jobid" "$work/slurm.log")
  local_jobs=$(grep "^localrule " "$work/slurm.log" | grep -vc "^localrule all:" || true)  # not the target
  echo "pair $pair: local -j2 $((t1 - t0)) s; SLURM profile $((t2 - t1)) s," \
    "$jobs SLURM jobs and $local_jobs local"
done
squeue -h -t all -o "%i %m %k" > "$work/requests.txt"  # every job's request (MinJobAge 3600)
compare() {
  python "$checkout/benchmarks/compare_results.py" "$work/local/results" "$work/slurm/results" \
    | tee "$work/compare.txt" | awk 'NF && $2 != "equal" {bad = 1; print "DIFFERS: " $0} END {exit bad}'
}
compare && echo "every result file equals the local run's by value"

if (( enforced )); then
  # a job given less memory than it uses is killed by its cgroup, and Snakemake says so;
  # then the file is made again with the profile's request
  target=results/uav/gramians_Q1.nc
  if (cd "$work/slurm" && snakemake "$target" "${slurm_args[@]}" --forcerun "$target" \
      --retries 0 --set-resources uav_gramians:mem_mb=150 > "$work/slurm_oom.log" 2>&1); then
    echo "a job with 150 MB was not stopped by the memory limit" >&2; exit 1
  fi
  grep -q "OUT_OF_MEMORY" "$work/slurm_oom.log"
  echo "a job given 150 MB was killed and reported OUT_OF_MEMORY"
  (cd "$work/slurm" && snakemake "$target" "${slurm_args[@]}" > "$work/slurm_oom_rerun.log" 2>&1)
fi

# a cancelled job is retried (profile: retries 1) and the rerun gives the same values: the
# training ensemble's first chunk is computed again (forced), and cancelled while it runs
(cd "$work/slurm" && snakemake results/wing/ensemble.nc "${slurm_args[@]}" \
  --forcerun results/wing/chunks/ensemble_0.nc > "$work/slurm_rerun.log" 2>&1) &
run=$!
for _ in $(seq 600); do
  id=$(squeue -h -t R -o "%i %j" | awk 'NR == 1 {print $1}')
  [[ -n $id ]] && break; sleep 0.2
done
[[ -n ${id:-} ]] || { echo "no SLURM job ran to cancel" >&2; exit 1; }
sleep 1; scancel "$id"; echo "cancelled SLURM job $id"
wait "$run"
grep -q "has been submitted with SLURM jobid" "$work/slurm_rerun.log"
compare && echo "after the cancelled job's retry every result file still equals the local run's"

# the record: wall times, job counts, and each job's cgroup peak against its request
python - "$checkout/benchmarks" "$work" "${local_s[*]}" "${slurm_s[*]}" "$jobs" "$local_jobs" \
  "$enforced" <<'PY'
import statistics
import sys
from pathlib import Path

bench, work = sys.argv[1], Path(sys.argv[2])
local_s, slurm_s = ([int(t) for t in arg.split()] for arg in sys.argv[3:5])
jobs, local_jobs, enforced = map(int, sys.argv[5:])
sys.path.insert(0, bench)
from provenance import write_record  # noqa: E402

unit = {"K": 1 / 1024, "M": 1, "G": 1024, "T": 1024**2}
request = {}
for line in (work / "requests.txt").read_text().splitlines():
    job, mem, rule = line.split(maxsplit=2)
    request[job] = (float(mem[:-1]) * unit[mem[-1]], rule)
jobs_mem = []
for line in (work / "peaks.txt").read_text().splitlines():
    job, peak = line.split()
    if job in request:
        mb, rule = request[job]
        jobs_mem.append({"job": job, "rule": rule, "peak_mb": int(peak), "request_mb": mb})
jobs_mem.sort(key=lambda r: -r["peak_mb"] / r["request_mb"])
ratios = [b / a for a, b in zip(local_s, slurm_s)]
payload = {
    "local_s": local_s, "slurm_s": slurm_s, "ratios": ratios,
    "median_ratio": statistics.median(ratios),
    "slurm_jobs": jobs, "local_jobs": local_jobs, "memory_enforced": bool(enforced),
    "jobs_sampled": len(jobs_mem), "jobs": jobs_mem,
}
print("SLURM/local wall:", ", ".join(f"{r:.2f}" for r in ratios),
      f"(median {payload['median_ratio']:.2f} of {len(ratios)} pairs)")
for r in jobs_mem[:3]:
    print(f"peak {r['peak_mb']} of {r['request_mb']:.0f} MB requested: {r['rule']}")
print(f"({len(jobs_mem)} of {jobs} SLURM jobs sampled)")
print("record:", write_record("slurm_smoke", payload))
PY
echo "smoke test passed ($work)"
