#!/usr/bin/env bash
# Runs every command of the README's sh blocks as written, from a scratch folder that sees the
# tree's jobs, weights, docs and build: a README example that does not run fails the suite.
# Learning runs are long, so a `train` or `campaign` line passes once it has finished its first
# iteration (then it is stopped); every other command must end with status 0. The server blocks run
# against a test server: its port for 8080, the suite's Redis for 10.0.0.5 (skipped, with a
# message, without LOCOMOD_TEST_REDIS_URL). `roscore` starts a private master on a free port for the
# commands after it (they are skipped, with a message, where ROS is not installed), and a command
# ending in `&` runs in the background until the script ends. Usage: readme_commands.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src="$1"
build="$2"
scratch="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
for d in jobs weights docs plans environments robots; do ln -s "$src/$d" "$d"; done
ln -s "$build" build
export LOCOMOD_HOME="$src"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
redis="${LOCOMOD_TEST_REDIS_URL:-}"
failures=0
ran=0

fail() { echo "FAIL: $1"; sed 's/^/    /' "$2" | tail -20; failures=$((failures + 1)); }

# The commands of every ```sh block but the front door's (make run / make test is CI itself),
# continuation lines joined, comments dropped.
commands() {
  awk '/^```sh$/ {inside = 1; next} /^```$/ {inside = 0; next}
       inside { sub(/[[:space:]]+#.*$/, ""); if ($0 ~ /\\$/) { sub(/\\$/, ""); line = line $0; next }
                print line $0; line = "" }' "$src/README.md" | sed 's/[[:space:]]\+/ /g' | grep -v '^make '
}

job_id=""
server_pid=""
no_ros=""
run_one() {
  local cmd="$1" log="$scratch/log"
  if [ -n "$no_ros" ] && [[ "$cmd" == *sim-robot* || "$cmd" == "build/locomod run "* ]]; then
    echo "skipped ($no_ros): $cmd"
    return
  fi
  cmd="${cmd//127.0.0.1:8080/127.0.0.1:$port}"
  cmd="${cmd//0.0.0.0:8080/127.0.0.1:$port}"
  cmd="${cmd//JOB_ID/$job_id}"
  case "$cmd" in
    *redis://10.0.0.5:6379*)
      if [ -z "$redis" ]; then echo "skipped (no LOCOMOD_TEST_REDIS_URL): $cmd"; return; fi
      cmd="${cmd//redis:\/\/10.0.0.5:6379/$redis}"
      cmd="${cmd//\"\$T\"/readme-token}" ;;
  esac
  ran=$((ran + 1))
  echo "run: $cmd"
  case "$cmd" in
    "roscore"*)
      if ! command -v roscore > /dev/null || build/locomod run --help 2>&1 | grep -q "not in this build"; then
        no_ros="no ROS in this build or on PATH"
        echo "skipped ($no_ros): $cmd"
        return
      fi
      local rosport
      rosport=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
      export ROS_MASTER_URI="http://127.0.0.1:$rosport"
      roscore -p "$rosport" > "$scratch/bg.$ran.log" 2>&1 &
      for _ in $(seq 100); do (exec 3<>"/dev/tcp/127.0.0.1/$rosport") 2>/dev/null && return; sleep 0.1; done
      fail "$cmd: the master did not answer" "$scratch/bg.$ran.log" ;;
    *" &")
      eval "exec ${cmd% &}" > "$scratch/bg.$ran.log" 2>&1 &
      sleep 0.5
      kill -0 $! 2>/dev/null || fail "$cmd: it stopped at once" "$scratch/bg.$ran.log" ;;
    "build/locomod serve "*)
      # Long-lived: started here (after the block before it stopped its server) and used by the
      # commands after it; stopped when the script ends.
      [ -z "$server_pid" ] || { kill "$server_pid"; wait "$server_pid"; }
      [[ "$cmd" == *--listen* ]] || cmd="$cmd --listen 127.0.0.1:$port"
      # exec: $! is then the server itself, so that killing it stops it (not just a subshell).
      eval "exec $cmd" >"$scratch/bg.$ran.log" 2>&1 &
      server_pid=$!
      for _ in $(seq 100); do
        build/locomod jobs --server "http://127.0.0.1:$port" --token readme-token >/dev/null 2>&1 &&
          kill -0 "$server_pid" 2>/dev/null && return
        sleep 0.1
      done
      fail "$cmd: the server did not answer" "$scratch/bg.$ran.log" ;;
    "build/locomod worker "*)
      eval "exec $cmd" >"$scratch/bg.$ran.log" 2>&1 &
      sleep 2
      kill -0 $! 2>/dev/null || fail "$cmd: the worker stopped" "$scratch/bg.$ran.log" ;;
    "build/locomod train "* | "build/locomod campaign "*)
      timeout -s INT 120 bash -c "$cmd" >"$log" 2>&1 &
      local pid=$!
      for _ in $(seq 1200); do grep -q " iteration   1/" "$log" && break; kill -0 $pid 2>/dev/null || break; sleep 0.1; done
      kill -INT $pid 2>/dev/null; wait $pid
      grep -q " iteration   1/" "$log" || fail "$cmd: no iteration finished" "$log"
      ! grep -qi "error" "$log" || fail "$cmd: printed an error" "$log" ;;
    *)
      timeout 300 bash -c "$cmd" >"$log" 2>&1
      local status=$?
      if [ "$status" -ne 0 ]; then fail "$cmd: exit status $status" "$log"; return; fi
      if [[ "$cmd" == *" submit "* && "$cmd" != *campaign* ]]; then
        job_id=$(head -1 "$log")
        # `weights` needs a finished iteration.
        for _ in $(seq 600); do
          build/locomod status "$job_id" --json --server "http://127.0.0.1:$port" | grep -q '"iteration": [1-9]' && break
          sleep 0.2
        done
      fi ;;
  esac
}

# The commands' stdin is not the list of commands (`locomod run` reads commands from its stdin).
while IFS= read -r c; do run_one "$c" < /dev/null; done < <(commands)
echo "readme commands: $ran run, $failures failed"
[ "$ran" -gt 0 ] && [ "$failures" -eq 0 ]
