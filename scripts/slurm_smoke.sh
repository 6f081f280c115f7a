#!/usr/bin/env bash
# End-to-end test of the SLURM profile on a single-node cluster set up on this machine.
#
#   sudo bash scripts/slurm_smoke.sh            (root: it installs and starts slurm + munge)
#
# 1. Installs slurm-wlm and munge from the distribution (Debian/Ubuntu) if missing, writes a
#    one-node slurm.conf without accounting (the case that used to hang), starts munged,
#    slurmctld and slurmd unless they run already.
# 2. Runs the quick config locally (-j2) and through profiles/slurm, and compares every
#    result file by value (benchmarks/compare_results.py; run times excepted).
# 3. Recomputes the training ensemble's first chunk through the profile, cancels its SLURM
#    job once it runs, and checks that the retry completes with the same values.
# 4. Stops the daemons it started, and removes the packages it installed (SMOKE_KEEP_PACKAGES=1
#    keeps them): with SLURM's client installed and no controller answering, every Snakemake
#    start waits about 9 s, because the SLURM executor plugin runs `scontrol show config`
#    when it is imported. Prints the wall time of both runs and the SLURM job count.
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
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge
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
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=300
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ReturnToService=2
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=smoke Nodes=$host Default=YES MaxTime=INFINITE State=UP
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

copy "$work/local"; copy "$work/slurm"
t0=$(date +%s); (cd "$work/local" && snakemake -j2 --configfile config/quick.yaml -q); t1=$(date +%s)
(cd "$work/slurm" && snakemake "${slurm_args[@]}" > "$work/slurm.log" 2>&1); t2=$(date +%s)
jobs=$(grep -c "has been submitted with SLURM jobid" "$work/slurm.log")
echo "local -j2: $((t1 - t0)) s; SLURM profile: $((t2 - t1)) s, $jobs SLURM jobs"
compare() {
  python "$checkout/benchmarks/compare_results.py" "$work/local/results" "$work/slurm/results" \
    | tee "$work/compare.txt" | awk 'NF && $2 != "equal" {bad = 1; print "DIFFERS: " $0} END {exit bad}'
}
compare && echo "every result file equals the local run's by value"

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
echo "smoke test passed ($work)"
