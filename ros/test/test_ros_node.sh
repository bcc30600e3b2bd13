#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Integration test of ufm_node against a real ROS master on loopback: starts roscore on
# a free port, the node, then ufm_ros_test_client (which publishes clouds and checks the
# meshes); checks the node's log lines; stops everything it started, also on failure.
# Environment: UFM_NODE, UFM_ROS_TEST_CLIENT, UFM_PUBLISH_CLOUD, UFM_GENERATE, ROSCORE,
# ROSLAUNCH, CMAKE (paths of the programs), UFM_BUILD_DIR (installed to try the launch file).
set -u

work=$(mktemp -d "${TMPDIR:-/tmp}/ufm_ros_test.XXXXXX")
roscore_pid=""
node_pid=""
publisher_pid=""
big_publisher_pid=""
launch_pid=""
bounded_pid=""
failures=0

check() { # description, then a command that must succeed
  local what=$1; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; failures=$((failures + 1)); fi
}

# Stops a process group started with setsid: TERM, then KILL after 10 s.
stop_group() {
  local pid=$1
  [ -n "$pid" ] || return 0
  kill -TERM -- "-$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do
    kill -0 -- "-$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL -- "-$pid" 2>/dev/null
  sleep 0.2
}

# Runs a command for at most $1 seconds in the background and waits for it: bash runs a
# trap only after a foreground command ends, but interrupts a wait at once.
bounded() {
  local seconds=$1; shift
  timeout "$seconds" "$@" &
  bounded_pid=$!
  wait "$bounded_pid"
  local code=$?
  bounded_pid=""
  return "$code"
}

cleanup() {
  # timeout passes the TERM on to the command it runs.
  [ -n "$bounded_pid" ] && kill -TERM "$bounded_pid" 2>/dev/null
  stop_group "$launch_pid"
  stop_group "$big_publisher_pid"
  stop_group "$publisher_pid"
  stop_group "$node_pid"
  stop_group "$roscore_pid"
  if [ "$failures" -ne 0 ]; then
    for log in roscore node node_bad_parameter publisher install launch node_cancel; do
      [ -f "$work/$log.log" ] && { echo "--- $log.log"; tail -n 40 "$work/$log.log"; }
    done
  fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# A port the kernel just handed out and released: free unless taken in between, in
# which case roscore fails to start and the next port is tried.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# Everything on loopback, every file ROS writes inside $work.
export ROS_IP=127.0.0.1
export ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$work/ros_home"
export ROS_LOG_DIR="$work/log"
mkdir -p "$ROS_HOME" "$ROS_LOG_DIR"

master_up() { # port: the master answers getPid
  python3 - "$1" <<'EOF' >/dev/null 2>&1
import sys, xmlrpc.client, socket
socket.setdefaulttimeout(2)
code, _, pid = xmlrpc.client.ServerProxy("http://127.0.0.1:%s" % sys.argv[1]).getPid("/ufm_test")
sys.exit(0 if code == 1 else 1)
EOF
}

started=no
for attempt in 1 2 3; do
  port=$(free_port)
  export ROS_MASTER_URI="http://127.0.0.1:$port"
  setsid "$ROSCORE" -p "$port" > "$work/roscore.log" 2>&1 < /dev/null &
  roscore_pid=$!
  for _ in $(seq 200); do # 20 s
    if master_up "$port"; then started=yes; break; fi
    kill -0 "$roscore_pid" 2>/dev/null || break
    sleep 0.1
  done
  [ "$started" = yes ] && break
  stop_group "$roscore_pid"
  roscore_pid=""
done
check "roscore answers on $ROS_MASTER_URI" test "$started" = yes
[ "$started" = yes ] || exit 1

# A bad parameter value stops the node at once, with a message naming it.
bounded 20 "$UFM_NODE" __name:=ufm_bad_parameter _schedule:=nonsense \
  > "$work/node_bad_parameter.log" 2>&1 < /dev/null
code=$?
check "a bad ~schedule exits 1 (got $code)" test "$code" -eq 1
check "a bad ~schedule is named" grep -q "~schedule must be coloured or jacobi" \
  "$work/node_bad_parameter.log"
bounded 20 "$UFM_NODE" __name:=ufm_bad_parameter _close_holes:=0 \
  > "$work/node_bad_parameter.log" 2>&1 < /dev/null
code=$?
check "a ~close_holes that is not a bool exits 1 (got $code)" test "$code" -eq 1

setsid "$UFM_NODE" __name:=ufm_node _input_topic:=points _threads:=2 _max_iterations:=100 \
  _no_such_parameter:=1 > "$work/node.log" 2>&1 < /dev/null &
node_pid=$!

bounded 110 "$UFM_ROS_TEST_CLIENT" __name:=ufm_test_client
code=$?
check "test client passed (exit $code)" test "$code" -eq 0
check "node still running after the clouds" kill -0 "$node_pid"

# The node's log: parameters, statistics, the errors of the clouds it cannot mesh.
log="$work/node.log"
check "node logs its parameters" grep -q "reconstructing clouds from /points: max_iterations 100" "$log"
check "node warns about an unknown parameter" grep -q "unknown parameter ~no_such_parameter" "$log"
check "node logs the statistics (4016 points, 8000 triangles)" \
  grep -q "mesh of 8000 triangles from 4016 points" "$log"
check "node logs the points' statistics (16 skipped)" grep -q "16 skipped (not finite)" "$log"
check "node logs the coplanar cloud's failure" \
  grep -q "ERROR.*no mesh for the cloud of 400 points in frame 'ufm_test_frame': degenerate input.*coplanar" "$log"
check "node logs the cloud without z" grep -q "ERROR.*the cloud has no field 'z'" "$log"

# The README's way to try the node: a generated cloud file through ufm_publish_cloud.
# A sphere of 3000 points closes into 2 * 3000 - 4 triangles.
"$UFM_GENERATE" "$work/sphere.xyz" -shape sphere -points 3000 -seed 5 > /dev/null
check "sphere cloud generated" test -s "$work/sphere.xyz"
setsid "$UFM_PUBLISH_CLOUD" "$work/sphere.xyz" __name:=ufm_publish_cloud _frame_id:=map \
  > "$work/publisher.log" 2>&1 < /dev/null &
publisher_pid=$!
sphere_meshed=no
for _ in $(seq 400); do # 40 s
  if grep -q "mesh of 5996 triangles from 3000 points" "$log"; then sphere_meshed=yes; break; fi
  sleep 0.1
done
check "the published sphere file is meshed (5996 triangles) within 40 s" \
  test "$sphere_meshed" = yes
check "publisher logs what it published" grep -q "published 3000 points of .*sphere.xyz on /points in frame 'map'" "$work/publisher.log"

# The installed package through roslaunch, as the README does it: the node of the
# launch file takes the name ufm_node, so the first one goes first. The publisher's
# cloud is latched: the launched node meshes it too.
stop_group "$node_pid"
check "node process group stopped" bash -c "! kill -0 -- -$node_pid 2>/dev/null"
node_pid=""
bounded 60 "$CMAKE" --install "$UFM_BUILD_DIR" --prefix "$work/prefix" > "$work/install.log" 2>&1
check "cmake --install of the package" test $? -eq 0
check "installed ufm_node in lib/pcl_ufm" test -x "$work/prefix/lib/pcl_ufm/ufm_node"
# roslaunch runs nodes on the machine "localhost", which a bare root without /etc/hosts
# (a debootstrap, a minimal container) cannot resolve: the installed launch file is
# included from one that names the loopback address as its machine.
cat > "$work/loopback.launch" <<'LAUNCH'
<launch>
  <machine name="loopback" address="127.0.0.1" default="true"/>
  <include file="$(find pcl_ufm)/launch/ufm.launch">
    <arg name="threads" value="1"/>
    <arg name="close_holes" value="true"/>
  </include>
</launch>
LAUNCH
CMAKE_PREFIX_PATH="$work/prefix" ROS_PACKAGE_PATH="$work/prefix/share:/usr/share" \
  setsid "$ROSLAUNCH" "$work/loopback.launch" \
  > "$work/launch.log" 2>&1 < /dev/null &
launch_pid=$!
launched=no
for _ in $(seq 400); do # 40 s
  if grep -q "mesh of 5996 triangles from 3000 points" "$work/launch.log"; then launched=yes; break; fi
  sleep 0.1
done
check "roslaunch of the installed ufm.launch meshes the sphere within 40 s" \
  test "$launched" = yes
check "the launch file passes its arguments" grep -q "close_holes 1, threads 1" "$work/launch.log"

# Cancelling: Ctrl-C during a long reconstruction stops the node within seconds, after
# progress lines, with no mesh. (Another name: the first node's private parameters are
# still on the parameter server.) 200,000 points take seconds; the first progress line
# comes 0.2 s into the reconstruction, the interrupt right after it.
stop_group "$launch_pid"
check "roslaunch process group stopped" bash -c "! kill -0 -- -$launch_pid 2>/dev/null"
launch_pid=""
"$UFM_GENERATE" "$work/big.xyz" -shape sphere -points 200000 -seed 7 > /dev/null
setsid "$UFM_NODE" __name:=ufm_node_cancel _input_topic:=big_points _progress_period:=0.2 \
  > "$work/node_cancel.log" 2>&1 < /dev/null &
node_pid=$!
setsid "$UFM_PUBLISH_CLOUD" "$work/big.xyz" __name:=ufm_publish_big points:=big_points \
  > /dev/null 2>&1 < /dev/null &
big_publisher_pid=$!
in_progress=no
for _ in $(seq 600); do # 60 s
  if grep -q "progress: " "$work/node_cancel.log"; then in_progress=yes; break; fi
  sleep 0.1
done
check "progress lines during the 200,000 points within 60 s" test "$in_progress" = yes
kill -INT "$node_pid"
node_exited=no
for _ in $(seq 100); do # 10 s
  if ! kill -0 "$node_pid" 2>/dev/null; then node_exited=yes; break; fi
  sleep 0.1
done
check "the node exits within 10 s of Ctrl-C" test "$node_exited" = yes
wait "$node_pid" 2>/dev/null
code=$?
[ "$node_exited" = yes ] && check "the interrupted node exits 0 (got $code)" test "$code" -eq 0
check "the node logs the cancellation" grep -q "^/ufm_node_cancel: reconstruction of the cloud of 200000 points cancelled" "$work/node_cancel.log"
check "no mesh for the cancelled cloud" bash -c "! grep -q 'mesh of' '$work/node_cancel.log'"

# Cleaning up: every process of the groups gone.
stop_group "$node_pid"
stop_group "$big_publisher_pid"
stop_group "$publisher_pid"
stop_group "$roscore_pid"
check "node process group stopped" bash -c "! kill -0 -- -$node_pid 2>/dev/null"
check "big publisher process group stopped" bash -c "! kill -0 -- -$big_publisher_pid 2>/dev/null"
check "publisher process group stopped" bash -c "! kill -0 -- -$publisher_pid 2>/dev/null"
check "roscore process group stopped" bash -c "! kill -0 -- -$roscore_pid 2>/dev/null"
node_pid=""
big_publisher_pid=""
publisher_pid=""
roscore_pid=""

echo "ros node test: $failures failed"
[ "$failures" -eq 0 ]
