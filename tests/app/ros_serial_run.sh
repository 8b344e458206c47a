#!/bin/sh
# E1 on resources/labs/ros-serial.lab through scripts/run-ros-serial.sh: Baxter over a ROS master
# of the test's own (loopback, a free port) with the simulated Baxter's node, the head over the
# emulated serial lines, the Kinect simulated.
#   ros_serial_run.sh ROOT BUILD OUT none     the whole run; the topics rosbag-recorded
#   ros_serial_run.sh ROOT BUILD OUT node     the robot's node killed 25 s in, restarted 5 s later
#   ros_serial_run.sh ROOT BUILD OUT master   the ROS master killed 25 s in
set -eu
root=$1 build=$2 out=$3 mode=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out" "$out.bag" && mkdir -p "$out"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
bag=""
[ "$mode" = none ] && bag=--bag
"$root/scripts/run-ros-serial.sh" --build "$build" --out "$out/e1" --port "$port" --lines "$out/lines" --fault "$mode" $bag > "$out/run.log" 2>&1 ||
  fail "the run failed: $(tail -5 "$out/run.log")"
grep -v '^running' "$out/run.log"
s=$out/e1
. "$(dirname "$0")/lab_run_checks.sh"
check_finished "$s" "$out/run.log"
check_head_on_participant "$s" "$root/resources/labs/ros-serial.lab"
check_kinect_continuous "$s"
# The robot moved over ROS: its left s1 joint (the figure eight's shoulder) left neutral.
awk -F, 'NR > 1 { d = $3 + 0.55; if (d < 0) d = -d; if (d > m) m = d } END { printf "robot: left s1 up to %.2f rad from neutral\n", m; exit !(m > 0.05) }' \
  "$s/streams/robot_state.csv" || fail "the robot never moved"
awk -F, 'NR > 1 { n++; r = $6 } END { printf "robot clock: %d joint-state stamps mapped, the last %.2f ms after its stamp\n", n, r / 1e6; exit !(n > 1000) }' \
  "$s/streams/clock_robot.csv" || fail "the robot's clock fit is missing"
case "$mode" in
  none)
    ROS_HOME="$out" rosbag info "$out/e1.bag" | tee "$out/bag.txt" | sed -n '/^types/,$p'
    grep -q 'baxter_core_msgs/JointCommand  \[19bfec8434dd568ab3c633d187c36f2e\]' "$out/bag.txt" || fail "the bag has no JointCommand of the robot's md5"
    grep -q '/robot/joint_states .* sensor_msgs/JointState' "$out/bag.txt" || fail "the bag has no joint states" ;;
  node)
    grep -q ',device_lost,"\?robot: no joint states' "$s/streams/events.csv" || fail "the node's loss is no device_lost event"
    grep -q ',device_back,"\?robot: joint states' "$s/streams/events.csv" || fail "the node's return is no device_back event"
    check_one_gap "$s/streams/robot_state.csv" 4 9 "robot"
    grep ',device_lost,\|,device_back,' "$s/streams/events.csv" ;;
  master)
    grep -q ',device_fault,"\?robot: the ROS master' "$s/streams/events.csv" || fail "the master's loss is no event"
    grep ',device_fault,' "$s/streams/events.csv" ;;
esac
echo "ros serial $mode ok"
