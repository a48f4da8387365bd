#!/usr/bin/env bash
# Starts N local aeromu servers on loopback (deploy/cyclonedds/loopback.xml)
# and records their PIDs; `stop` signals exactly those PIDs.
#
#   deploy/start-servers.sh N [--domain D] [--threads T] [--dir DIR]   start N servers
#   deploy/start-servers.sh stop [--dir DIR]                           SIGTERM them (SIGKILL after 30 s)
#   deploy/start-servers.sh status [--dir DIR]
#
# DIR (default ./aeromu-servers) holds servers.pid (one "PID SERVER_ID" a line)
# and one log per server. The binary is $AEROMU_SERVER or build/server/aeromu-server.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${AEROMU_SERVER:-${AEROMU_BUILD_DIR:-$root/build}/server/aeromu-server}"
config="$root/deploy/cyclonedds/loopback.xml"

usage() { sed -n '2,11p' "$0" >&2; exit 2; }
[ $# -ge 1 ] || usage
cmd="$1"; shift
dir="./aeromu-servers"; domain=0; threads=1
while [ $# -gt 0 ]; do
  case "$1" in
    --dir) dir="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    *) usage ;;
  esac
done
pidfile="$dir/servers.pid"

alive() { kill -0 "$1" 2>/dev/null; }
# True if PID still runs our binary (guards against a recycled PID).
ours() { [ "$(readlink -f "/proc/$1/exe" 2>/dev/null)" = "$(readlink -f "$bin")" ]; }

case "$cmd" in
  stop)
    [ -f "$pidfile" ] || { echo "no $pidfile" >&2; exit 1; }
    pids=()
    while read -r pid id; do
      if alive "$pid" && ours "$pid"; then kill -TERM "$pid"; pids+=("$pid"); echo "SIGTERM $pid ($id)"; fi
    done < "$pidfile"
    for _ in $(seq 1 300); do  # 30 s, bounded
      left=(); for p in "${pids[@]}"; do alive "$p" && left+=("$p"); done
      [ ${#left[@]} -eq 0 ] && break
      sleep 0.1
    done
    for p in "${pids[@]}"; do
      if alive "$p" && ours "$p"; then kill -KILL "$p"; echo "SIGKILL $p"; fi
    done
    rm -f "$pidfile"
    ;;
  status)
    [ -f "$pidfile" ] || { echo "no servers recorded in $pidfile"; exit 0; }
    while read -r pid id; do
      if alive "$pid" && ours "$pid"; then echo "$id pid $pid running"; else echo "$id pid $pid gone"; fi
    done < "$pidfile"
    ;;
  *)
    [[ "$cmd" =~ ^[0-9]+$ && "$cmd" -ge 1 && "$cmd" -le 16 ]] || { echo "N must be 1..16" >&2; usage; }
    [ -x "$bin" ] || { echo "no server binary at $bin (build first, or set AEROMU_SERVER)" >&2; exit 1; }
    if [ -f "$pidfile" ]; then echo "$pidfile exists: run '$0 stop --dir $dir' first" >&2; exit 1; fi
    mkdir -p "$dir"
    : > "$pidfile"
    for i in $(seq 1 "$cmd"); do
      id="$(hostname)-local-$i"
      OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
        nohup "$bin" --dds-config "$config" --domain "$domain" --server-id "$id" --threads "$threads" \
        > "$dir/$id.log" 2>&1 < /dev/null &
      echo "$! $id" >> "$pidfile"
      echo "started $id pid $! (log $dir/$id.log)"
    done
    ;;
esac
