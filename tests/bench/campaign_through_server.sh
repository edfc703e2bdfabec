#!/usr/bin/env bash
# Measurement, not a test: jobs/morf/campaign.json through `locomod serve --redis` with two
# `locomod worker` processes, the server killed (SIGKILL) KILLS times at random moments during the
# campaign and started again each time; at the end every step's best_mean weights are fetched from
# the server and compared with weights/morf/ byte for byte (docs/campaigns.md, "On the job server").
#
#   tests/bench/campaign_through_server.sh [LOCOMOD] [KILLS] [CAMPAIGN]
set -euo pipefail
home=$(cd "$(dirname "$0")/../.." && pwd)
locomod=${1:-$home/build/locomod}
kills=${2:-2}
campaign=${3:-$home/jobs/morf/campaign.json}
weights="$home/weights/$(basename "$(dirname "$campaign")")"
tmp=$(mktemp -d)
redis_port=${LOCOMOD_BENCH_REDIS_PORT:-6395}
port=${LOCOMOD_BENCH_PORT:-18795}
server="http://127.0.0.1:$port"
pids=()
cleanup() {
  kill "${pids[@]}" 2>/dev/null || true
  redis-cli -p "$redis_port" shutdown nosave >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT
cd "$home"

redis-server --port "$redis_port" --bind 127.0.0.1 --save "" --appendonly no --daemonize yes \
  --logfile "$tmp/redis.log"
for _ in $(seq 50); do redis-cli -p "$redis_port" ping >/dev/null 2>&1 && break; sleep 0.1; done
start_server() {
  "$locomod" serve --listen "127.0.0.1:$port" --data "$tmp/data" --redis "redis://127.0.0.1:$redis_port" \
    >> "$tmp/serve.log" 2>&1 &
  serve_pid=$!
  pids+=("$serve_pid")
  for _ in $(seq 100); do curl -sf "$server/health" >/dev/null && return; sleep 0.1; done
  echo "server did not start: $(tail -5 "$tmp/serve.log")" >&2
  exit 1
}
start_server
for w in 1 2; do
  "$locomod" worker --redis "redis://127.0.0.1:$redis_port" --name "worker-$w" >> "$tmp/worker-$w.log" 2>&1 &
  pids+=($!)
done

start=$(date +%s)
id=$("$locomod" submit "$campaign" --server "$server")
echo "campaign $id submitted" >&2
state() { "$locomod" campaigns "$id" --json --server "$server" 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])' || echo unreachable; }
for k in $(seq "$kills"); do
  sleep $(( 60 + RANDOM % 240 ))
  [ "$(state)" = running ] || break
  done_steps=$("$locomod" campaigns "$id" --json --server "$server" | python3 -c 'import json,sys; print(json.load(sys.stdin)["steps_done"])')
  kill -9 "$serve_pid"
  echo "kill $k: server killed at $(( $(date +%s) - start )) s, $done_steps steps done" >&2
  start_server
done
while [ "$(state)" = running ]; do sleep 5; done
wall=$(( $(date +%s) - start ))

"$locomod" campaigns "$id" --server "$server"
same=0 differ=0
while read -r step job; do
  "$locomod" weights "$job" --kind best_mean --out "$tmp/$step.json" --server "$server"
  if cmp -s "$tmp/$step.json" "$weights/$step.json"; then same=$((same + 1))
  else differ=$((differ + 1)); echo "  $step: differs from $weights/$step.json" >&2; fi
done < <("$locomod" campaigns "$id" --json --server "$server" |
         python3 -c 'import json,sys; [print(s["id"], s["job"]) for s in json.load(sys.stdin)["steps"] if s["job"]]')
echo "campaign through the server, 2 Redis workers, $kills kills: state $(state), $wall s wall"
echo "  weight sets identical to the committed ones: $same of $((same + differ))"
[ "$differ" -eq 0 ] && [ "$(state)" = done ]
