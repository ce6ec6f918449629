#!/usr/bin/env bash
# A one-node SLURM cluster for the tests, from Debian's slurmctld, slurmd and munge, in a
# temporary folder: no system file is touched and nothing else on the machine is used.
#   slurm.sh start DIR   generates a munge key and a slurm.conf for this host (its CPU count,
#                        free ports), starts munged, slurmctld and slurmd, and waits until sinfo
#                        shows the node idle; DIR/env then holds `export SLURM_CONF=...`
#   slurm.sh stop DIR    stops the three daemons (whatever state they are in) and removes DIR
# Exit status 77 from start: the SLURM or munge programs are not installed (the tests that
# need the cluster are then skipped; packaging/debian-packages.txt lists them, so CI has them).
set -uo pipefail
cmd=${1:-}
dir=${2:-}
if [ -z "$cmd" ] || [ -z "$dir" ]; then
  echo "usage: $0 start|stop DIR" >&2
  exit 2
fi

stop_daemon() {  # pidfile name
  local f="$dir/$1.pid"
  [ -f "$f" ] || return 0
  local pid
  pid=$(cat "$f" 2>/dev/null)
  [ -n "$pid" ] || return 0
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null
}

if [ "$cmd" = stop ]; then
  [ -d "$dir" ] || exit 0
  # Jobs first (a step left running would keep slurmd busy), then the daemons.
  if [ -f "$dir/env" ]; then
    (. "$dir/env" && scancel --full --quiet --user="$(id -un)" 2>/dev/null) || true
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
  rm -rf "$dir"
  echo "slurm.sh: stopped, $dir removed"
  exit 0
fi

[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
for p in munged slurmctld slurmd sbatch sinfo squeue scancel; do
  if ! command -v "$p" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$p" ]; then
    echo "slurm.sh: $p is not installed (Debian packages slurmctld slurmd slurm-client munge)" >&2
    exit 77
  fi
done
export PATH="$PATH:/usr/sbin"
if [ -e "$dir" ]; then
  "$0" stop "$dir" >/dev/null
fi
mkdir -p "$dir"/{state,spool,log} && chmod 700 "$dir"
dir=$(cd "$dir" && pwd)
host=$(hostname -s)
cpus=$(nproc)
user=$(id -un)

# Two free TCP ports for slurmctld and slurmd (the system's 6817/6818 may be taken): a port
# nobody answers on, from a range above the usual services.
free_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 40000))
    [ "$p" = "${1:-}" ] && continue
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return 0
    fi
  done
  return 1
}
port1=$(free_port) && port2=$(free_port "$port1") ||
  { echo "slurm.sh: no free TCP port" >&2; exit 1; }

head -c 1024 /dev/urandom > "$dir/munge.key"
chmod 400 "$dir/munge.key"
force=""
[ "$(id -u)" -eq 0 ] && force="--force"
munged $force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" ||
  { echo "slurm.sh: munged did not start" >&2; cat "$dir/log/munged.log" >&2; exit 1; }

cat > "$dir/slurm.conf" <<CONF
ClusterName=seawaytest
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmctldPort=$port1
SlurmdPort=$port2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
export SLURM_CONF="$dir/slurm.conf"

start=$(date +%s%N)
slurmctld -i || { echo "slurm.sh: slurmctld did not start" >&2; cat "$dir/log/slurmctld.log" >&2; "$0" stop "$dir"; exit 1; }
slurmd || { echo "slurm.sh: slurmd did not start" >&2; cat "$dir/log/slurmd.log" >&2; "$0" stop "$dir"; exit 1; }
for _ in $(seq 600); do
  state=$(sinfo -h -n "$host" -o '%t' 2>/dev/null | head -1)
  if [ "$state" = idle ]; then
    printf 'slurm.sh: node %s idle (%d CPUs) after %.1f s; %s\n' "$host" "$cpus" \
      "$(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { print (b - a) / 1e9 }')" "$dir/env"
    exit 0
  fi
  sleep 0.1
done
echo "slurm.sh: the node did not become idle in 60 s (state '$state')" >&2
tail -20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2
"$0" stop "$dir"
exit 1
