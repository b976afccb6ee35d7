# Sourced by tests/slurm_sweep.sh from its work folder: starts a single-node Slurm of its own
# (munged, slurmctld and slurmd from Debian's munge and slurm-wlm), every file of it under
# $PWD/slurm: its own slurm.conf (SLURM_CONF, exported, so that sbatch, squeue and scancel talk to
# it and to nothing else), its own MUNGE key and socket, its own state, spool, logs and pid files,
# and loopback ports of its own, so that a machine's own Slurm or MUNGE (if any) is not touched.
#
# Needs root (slurmd runs each job as its submitter, which takes root; CI runs as root), the
# commands munged, slurmctld, slurmd, sbatch, squeue, scancel, scontrol and sinfo, and python3 (free
# ports). When any of that is missing or the cluster does not come up, it exits 77 (ctest's
# SKIP_RETURN_CODE) with the reason and the daemons' logs.
#
# A requeued job waits cred_expire before it starts again (120 s by default): 10 s here.
# The node declares the CPUs this process may use (nproc) and no memory limit; no cgroup plugins
# (proctrack/pgid, task/none), so that it runs in a container without cgroup delegation.
# Every process it starts is kept in `slurm_pids` and stopped at exit, after cancelling every job
# of this cluster (slurm_stop).
skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}

slurm_pids=()
slurm_stop() {
  if [ -n "${SLURM_CONF:-}" ] && ((${#slurm_pids[@]})); then
    scancel --user=root 2> /dev/null || true
    for _ in $(seq 1 50); do
      [ -z "$(squeue -h 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  # Only the processes started here, by their ids (each leads its own process group).
  for pid in "${slurm_pids[@]}"; do kill -TERM -- "-$pid" 2> /dev/null || true; done
  sleep 1
  for pid in "${slurm_pids[@]}"; do kill -KILL -- "-$pid" 2> /dev/null || true; done
}
trap slurm_stop EXIT

slurm_logs() {
  for log in "$slurm_dir"/*.log; do
    echo "--- $log"
    tail -n 30 "$log"
  done
}

[ "$(id -u)" -eq 0 ] || skip "the Slurm test needs root (slurmd runs each job as its submitter)"
for command in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo python3; do
  command -v "$command" > /dev/null ||
    skip "'$command' not found: install Debian's slurm-wlm and munge (scripts/setup.sh does)"
done

slurm_dir=$PWD/slurm
rm -rf "$slurm_dir"
mkdir -p "$slurm_dir"/{munge,state,spool}
chmod 700 "$slurm_dir" "$slurm_dir/munge"

# MUNGE: a key of its own (1024 random bytes, as mungekey makes), a socket of its own.
head -c 1024 /dev/urandom > "$slurm_dir/munge/munge.key"
chmod 400 "$slurm_dir/munge/munge.key"
munge_socket=$slurm_dir/munge/munge.socket
# --force: the socket's folder lies under a world-writable /tmp, which munged otherwise refuses.
setsid munged --foreground --force --socket="$munge_socket" --key-file="$slurm_dir/munge/munge.key" \
  --pid-file="$slurm_dir/munge/munged.pid" --seed-file="$slurm_dir/munge/munged.seed" \
  --log-file="$slurm_dir/munged.log" > "$slurm_dir/munged.out" 2>&1 &
slurm_pids+=($!)
for _ in $(seq 1 50); do
  [ -S "$munge_socket" ] && break
  sleep 0.1
done
[ -S "$munge_socket" ] || {
  slurm_logs
  skip "munged did not start"
}

read -r ctld_port slurmd_port < <(python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets: s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in sockets))')
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$slurm_dir/slurm.conf
cat > "$SLURM_CONF" << EOF
ClusterName=rigidcal-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket,cred_expire=10
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/slurmctld.log
SlurmdLogFile=$slurm_dir/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=5
NodeName=rigidcal-node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=rigidcal-node Default=YES MaxTime=INFINITE State=UP
EOF

setsid slurmctld -D -i > "$slurm_dir/slurmctld.out" 2>&1 &
slurm_pids+=($!)
setsid slurmd -D -N rigidcal-node > "$slurm_dir/slurmd.out" 2>&1 &
slurm_pids+=($!)
node_state=
for _ in $(seq 1 100); do
  node_state=$(sinfo -h -n rigidcal-node -o %T 2> /dev/null || true)
  [ "$node_state" = idle ] && break
  sleep 0.2
done
[ "$node_state" = idle ] || {
  slurm_logs
  skip "the single-node Slurm did not come up (node state '${node_state:-none}')"
}
echo "Slurm up: slurmctld on 127.0.0.1:$ctld_port, node rigidcal-node ($cpus CPUs), SLURM_CONF=$SLURM_CONF"
