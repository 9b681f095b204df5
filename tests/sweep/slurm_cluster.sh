# SPDX-License-Identifier: GPL-3.0-or-later
# slurm_cluster.sh: sourced by the Slurm tests: start_cluster DIR starts a one-node Slurm
# cluster of this host in DIR (munged, slurmctld, slurmd; no systemd, no cgroups:
# proctrack/linuxproc, task/none; 127.0.0.1 only, ports of its own), exports SLURM_CONF, and
# fails saying why when a daemon does not come up; stop_cluster stops each daemon it started,
# by its pid. Needs root (slurmd runs jobs as their users) and Debian's slurm-wlm and munge.
cluster_pids=""

cluster_fail() { echo "slurm cluster: $*" >&2; for f in "$cluster_dir"/*.log; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 15 "$f" >&2; }; done; return 1; }

start_cluster() {
  cluster_dir=$1
  for tool in munged slurmctld slurmd sbatch squeue scancel; do
    command -v $tool >/dev/null || PATH=$PATH:/usr/sbin command -v $tool >/dev/null ||
      { cluster_fail "$tool not found (apt-get install -y slurm-wlm munge)"; return 1; }
  done
  PATH=$PATH:/usr/sbin
  [ "$(id -u)" = 0 ] || { cluster_fail "needs root (slurmd runs the jobs as their users)"; return 1; }
  mkdir -p "$cluster_dir/munge" "$cluster_dir/state" "$cluster_dir/spool"
  # munge: a key and a socket of our own, owned by the munge user, as munged demands
  dd if=/dev/urandom of="$cluster_dir/munge/munge.key" bs=1024 count=1 2>/dev/null
  chmod 700 "$cluster_dir/munge"; chmod 400 "$cluster_dir/munge/munge.key"
  chown -R munge:munge "$cluster_dir/munge" 2>/dev/null || { cluster_fail "no munge user"; return 1; }
  chmod 755 "$cluster_dir" # munged checks the folders above its socket
  runuser -u munge -- munged --key-file="$cluster_dir/munge/munge.key" \
    --socket="$cluster_dir/munge/socket" --pid-file="$cluster_dir/munge/munged.pid" \
    --log-file="$cluster_dir/munge/munged.log" --seed-file="$cluster_dir/munge/seed" \
    --force >"$cluster_dir/munged.log" 2>&1 || { cluster_fail "munged did not start"; return 1; }
  cluster_pids="$(cat "$cluster_dir/munge/munged.pid")"
  munge -S "$cluster_dir/munge/socket" -n | unmunge -S "$cluster_dir/munge/socket" >/dev/null 2>&1 ||
    { cluster_fail "munge credentials do not decode"; return 1; }
  local node port
  node=$(hostname -s)
  port=$((20000 + ($$ % 20000)))
  eval "$(slurmd -C | head -n 1 | tr ' ' '\n' | grep -E '^(CPUs|RealMemory)=')"
  cat >"$cluster_dir/slurm.conf" <<CONF
ClusterName=bilayertest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$cluster_dir/munge/socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
KillWait=5
MinJobAge=600
SchedulerType=sched/builtin
StateSaveLocation=$cluster_dir/state
SlurmdSpoolDir=$cluster_dir/spool
SlurmctldPidFile=$cluster_dir/slurmctld.pid
SlurmdPidFile=$cluster_dir/slurmd.pid
SlurmctldLogFile=$cluster_dir/slurmctld.log
SlurmdLogFile=$cluster_dir/slurmd.log
NodeName=$node NodeAddr=127.0.0.1 CPUs=$CPUs RealMemory=$RealMemory State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$cluster_dir/slurm.conf
  slurmctld -f "$SLURM_CONF" -i || { cluster_fail "slurmctld did not start"; return 1; }
  for _ in $(seq 50); do [ -s "$cluster_dir/slurmctld.pid" ] && break; sleep 0.1; done
  cluster_pids="$cluster_pids $(cat "$cluster_dir/slurmctld.pid" 2>/dev/null)"
  slurmd -f "$SLURM_CONF" || { cluster_fail "slurmd did not start"; return 1; }
  for _ in $(seq 50); do [ -s "$cluster_dir/slurmd.pid" ] && break; sleep 0.1; done
  cluster_pids="$cluster_pids $(cat "$cluster_dir/slurmd.pid" 2>/dev/null)"
  for _ in $(seq 100); do
    sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)' && return 0
    sleep 0.2
  done
  cluster_fail "the node never became idle: $(sinfo -h -o '%T %E' 2>&1)"
}

stop_cluster() {
  local pid
  for pid in $cluster_pids; do kill "$pid" 2>/dev/null; done
  for pid in $cluster_pids; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  cluster_pids=""
}
