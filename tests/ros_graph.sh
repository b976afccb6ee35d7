# Sourced by the ROS tests (ros_end_to_end.sh, ros_bag_import.sh) from their work folder: starts a
# roscore on a loopback port of its own, so that parallel tests and a user's roscore do not meet,
# waits until it answers (or exits 1 with its log), and keeps every process the test starts in
# `pids`, killed by process group when the test exits. Sets ROS_MASTER_URI and the ROS folders.
pids=()
cleanup() {
  # Only the processes this script started, by their ids (each leads its own process group).
  for pid in "${pids[@]}"; do kill -INT -- "-$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${pids[@]}"; do kill -KILL -- "-$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME=$PWD/ros_home ROS_LOG_DIR=$PWD/ros_log
setsid roscore -p "$port" > roscore.log 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do
  python3 -c "import xmlrpc.client; xmlrpc.client.ServerProxy('$ROS_MASTER_URI').getSystemState('/probe')" \
    2> /dev/null && break
  sleep 0.2
done
python3 -c "import xmlrpc.client; xmlrpc.client.ServerProxy('$ROS_MASTER_URI').getSystemState('/probe')" \
  || { echo "roscore did not start on port $port"; cat roscore.log; exit 1; }
echo "roscore on $ROS_MASTER_URI"
