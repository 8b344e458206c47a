#!/usr/bin/env bash
# E1 over Baxter on ROS 1 and the active head on serial lines, with no robot or head attached:
# starts a ROS master on loopback, the simulated Baxter's node (gazelab-baxter-sim) and the
# head's emulator (gazelab-head-emulator), runs `gazelab-cli run E1` on
# resources/labs/ros-serial.lab against them, and stops them all, whatever happens.
#   scripts/run-ros-serial.sh --out DIR [--port N] [--lines DIR] [--bag] [--fault KIND] [--build DIR] [--exec CMD ...]
#     --port N     the master's port (default 11311; `free`: one the system has free)
#     --lines DIR  where the emulated serial lines are made (default /tmp/gazelab-head)
#     --bag        also rosbag-record the robot's topics into DIR.bag
#     --fault KIND mid-run, 25 s in: `node` kills the robot's node and restarts it 5 s later;
#                  `master` kills the ROS master; `serial` unplugs the servo line for 3 s and
#                  the operator re-arms the head 8 s after it is back
#     --exec CMD   run CMD (the rest of the line) instead of `gazelab-cli run E1`, with the lab
#                  file in GAZELAB_LAB and the session folder in GAZELAB_OUT (the workstation's test)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="" port=11311 lines=/tmp/gazelab-head bag=0 fault=none build="$here/build" exec_cmd=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --lines) lines=$2; shift 2 ;;
    --bag) bag=1; shift ;;
    --fault) fault=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --exec) shift; exec_cmd=("$@"); break ;;
    *) sed -n '2,15p' "$0"; exit 2 ;;
  esac
done
[ -n "$out" ] || { sed -n '2,15p' "$0"; exit 2; }
[ "$port" = free ] && port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
case "$fault" in none|node|master|serial) ;; *) echo "run-ros-serial: --fault is node, master or serial" >&2; exit 2 ;; esac
[ -x "$build/app/gazelab-baxter-sim" ] || { echo "run-ros-serial: $build/app/gazelab-baxter-sim is missing (this build has no ROS: see the README)" >&2; exit 1; }

export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="${TMPDIR:-/tmp}/gazelab-ros-$port"
work=$(mktemp -d)
pids=()
bag_pid=""
cleanup() {
  # rosbag's recorder is a child of its wrapper; it closes the bag on SIGINT only.
  if [ -n "$bag_pid" ]; then
    pkill -INT -P "$bag_pid" 2> /dev/null || true
    for i in $(seq 50); do [ -e "$out.bag.active" ] || break; sleep 0.1; done
  fi
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  wait 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
log() { echo "run-ros-serial: $*"; }

sed -e "s|http://127.0.0.1:11311|$ROS_MASTER_URI|" -e "s|/tmp/gazelab-head|$lines|g" "$here/resources/labs/ros-serial.lab" > "$work/ros-serial.lab"
rosmaster --core -p "$port" > "$work/master.log" 2>&1 & master=$!; pids+=("$master")
for i in $(seq 100); do rostopic list > /dev/null 2>&1 && break; sleep 0.1; done
rostopic list > /dev/null 2>&1 || { log "the master did not start: $(cat "$work/master.log")"; exit 1; }
"$build/app/gazelab-baxter-sim" > "$work/node.log" 2>&1 & node=$!; pids+=("$node")
emulator_faults=()
[ "$fault" = serial ] && emulator_faults=(--unplug-at 25 --unplug-for 3)
mkdir -p "$lines"
"$build/app/gazelab-head-emulator" --dir "$lines" "${emulator_faults[@]}" > "$work/emulator.log" 2>&1 & pids+=("$!")
for i in $(seq 100); do rostopic list 2> /dev/null | grep -q /robot/joint_states && [ -e "$lines/servos" ] && break; sleep 0.1; done
log "master $ROS_MASTER_URI, robot node and head emulator up"
if [ "$bag" = 1 ]; then
  rosbag record -O "$out.bag" /robot/joint_states /robot/limb/left/joint_command /robot/limb/right/joint_command \
    /robot/limb/left/set_speed_ratio /robot/limb/right/set_speed_ratio /robot/head/command_head_pan /robot/head/head_state \
    /robot/limb/left/endpoint_state /robot/limb/right/endpoint_state /robot/xdisplay > "$work/bag.log" 2>&1 & bag_pid=$!
fi

faults() {
  sleep 25
  case "$fault" in
    node) log "killing the robot's node"; kill -9 "$node"; sleep 5
          "$build/app/gazelab-baxter-sim" > "$work/node2.log" 2>&1 & echo $! > "$work/node2.pid"; log "robot node restarted" ;;
    master) log "killing the ROS master"; kill -9 "$master" ;;
    serial) sleep 11; log "the operator re-arms the head"; echo r ;;
  esac
}
status=0
if [ ${#exec_cmd[@]} -gt 0 ]; then
  GAZELAB_LAB="$work/ros-serial.lab" GAZELAB_OUT="$out" "${exec_cmd[@]}" || status=$?
else
  faults | "$build/app/gazelab-cli" run E1 --lab "$work/ros-serial.lab" --participant P01 --seed 3 --out "$out" || status=$?
fi
[ -f "$work/node2.pid" ] && pids+=("$(cat "$work/node2.pid")")
exit $status
