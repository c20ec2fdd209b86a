#!/usr/bin/env bash
# The simulated 3D range brick end to end on loopback, in real processes: sfc-brick with the
# dds-publisher plugin, and sfc-listen subscribers.
#   routes:   reports reach the operator and archive partitions and nowhere else; a subscriber
#             that joins late gets the reports published before it came
#   sigkill:  reports stored while no station listens survive the brick's SIGKILL: the brick restarted
#             on the same spool replays them, so every sequence number arrives at a station
#   security: DDS Security from the manifest: an authenticated station gets the reports, an
#             unauthenticated one nothing
set -euo pipefail
brick=$1 listen=$2 configs=$3 case=$4
work=$(mktemp -d)
pids=()
brick_pid=$$
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
# A DDS domain no other test process holds (the same lock files as the C++ tests' domains).
domain=
for k in $(seq 0 199); do
  d=$(( ($$ + k) % 200 + 1 ))
  exec {domain_lock}>"${TMPDIR:-/tmp}/sfc-test-dds-domain-$d.lock"
  if flock -n "$domain_lock"; then domain=$d; break; fi
  exec {domain_lock}>&-
done
[ -n "$domain" ] || domain=$(( $$ % 200 + 1 ))
dds_config=$configs/dds/loopback.xml

fail() {
  echo "FAIL: $*"
  for f in "$work"/*.log "$work"/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f" | cut -c1-300; }; done
  exit 1
}

cat > "$work/brick.yaml" <<EOF
brick: e2e-ranger
health_period: 1.0
supervision: {watchdog: 60}
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config: {scene: $configs/scenes/sedan_exhaust.yaml, calibration: $configs/calibration/sim-ranger.yaml,
             realtime: false, passes: 1, loop: true}
  - {name: mesher, kind: fusion, plugin: range-mesh, inputs: {images: {from: scanner.images, capacity: 2}},
     config: {calibration: $configs/calibration/sim-ranger.yaml}}
  - {name: segmenter, kind: fusion, plugin: segment, inputs: {mesh: {from: mesher.mesh, capacity: 2}}}
  - {name: fitter, kind: fusion, plugin: superquadric-fit, inputs: {parts: {from: segmenter.parts, capacity: 2}},
     config: {min_points: 3000}}   # smaller parts are dropped: their points travel as unexplained points
  - name: uplink
    kind: comms
    plugin: dds-publisher
    inputs:
      reports: fitter.superquadrics
      parts: segmenter.parts
      health: {from: brick.health, policy: drop-oldest, capacity: 4}
    config:
      domain: $domain
      dds_config: $dds_config
      spool: {directory: $work/spool}
      routes:
        reports: {partitions: [operator, archive], history: 32}
        health: {partitions: [operator], history: 1}
EOF

# listen NAME PARTITION [ARGS...]: a background subscriber writing JSON lines to NAME.out.
listen_bg() {
  local name=$1 partition=$2
  shift 2
  "$listen" --config "$dds_config" --domain "$domain" --partition "$partition" --json "$@" \
    > "$work/$name.out" 2> "$work/$name.log" &
  pids+=($!)
  echo $!
}
reports() { grep '"type":"report"' "$work/$1.out" 2>/dev/null | sed -E 's/.*"sequence":([0-9]+).*/\1/' || true; }
report_count() { reports "$1" | wc -l; }
# wait_for NAME N SECONDS: until NAME has received N reports.
wait_for() {
  local deadline=$(( SECONDS + $3 ))
  while [ "$(report_count "$1")" -lt "$2" ]; do
    [ $SECONDS -lt $deadline ] || fail "$1 received $(report_count "$1") of $2 reports within $3 s"
    kill -0 "$brick_pid" 2>/dev/null || fail "sfc-brick died while $1 waited for report $2"
    sleep 0.5
  done
}
start_brick() {
  "$brick" run "$work/brick.yaml" >> "$work/brick.out" 2>> "$work/brick.log" &
  brick_pid=$!
  pids+=($brick_pid)
}

case $case in
routes)
  listen_bg operator operator > /dev/null
  listen_bg experts nuclear-experts > /dev/null
  start_brick
  wait_for operator 3 240
  # The archive joins late: transient-local history brings it what was published before.
  listen_bg archive archive > /dev/null
  wait_for operator 6 240
  wait_for archive 6 60
  kill -TERM $brick_pid
  wait $brick_pid || fail "sfc-brick exited $? after SIGTERM"
  first_archive=$(reports archive | sort -n | head -1)
  [ "$first_archive" = 1 ] || fail "the late archive subscriber's first report is #$first_archive, not #1"
  [ "$(reports operator | head -6 | tr '\n' ' ')" = "1 2 3 4 5 6 " ] || fail "operator got $(reports operator | tr '\n' ' ')"
  grep -q '"type":"health"' "$work/operator.out" || fail "no health sample reached the operator"
  [ ! -s "$work/experts.out" ] || fail "the nuclear-experts partition received: $(head -c 300 "$work/experts.out")"
  grep -q '"unexplained_point_count":[1-9]' "$work/operator.out" || fail "no report carried unexplained points"
  echo "PASS: operator got #1-6, archive joined late and got #1 on, nuclear-experts got nothing"
  ;;
sigkill)
  # A station listens, then goes away: the brick keeps fitting, and stores what nobody acknowledges.
  first=$(listen_bg first operator)
  start_brick
  wait_for first 2 240
  kill -INT "$first"
  wait "$first" 2>/dev/null || true
  deadline=$(( SECONDS + 240 ))
  until [ "$(ls "$work/spool/reports" 2>/dev/null | grep -c '\.rec$')" -ge 2 ]; do
    [ $SECONDS -lt $deadline ] || fail "the spool never held 2 unacknowledged reports"
    sleep 0.5
  done
  kill -9 $brick_pid
  wait $brick_pid 2>/dev/null || true
  stored=$(ls "$work/spool/reports" | grep -c '\.rec$')
  # A station comes back, and the brick restarts on the same spool.
  listen_bg second operator > /dev/null
  start_brick
  # The restarted brick says what its spool holds once it has opened it (seconds on a loaded machine).
  deadline=$(( SECONDS + 60 ))
  until grep -q "unacknowledged record" "$work/brick.log"; do
    [ $SECONDS -lt $deadline ] || fail "the restarted brick did not report its spool within 60 s"
    kill -0 "$brick_pid" 2>/dev/null || fail "the restarted sfc-brick died"
    sleep 0.5
  done
  grep -q "$stored unacknowledged record" "$work/brick.log" ||
    fail "the restarted brick did not find the $stored stored reports: $(grep 'unacknowledged record' "$work/brick.log")"
  seen=$(cat <(reports first) <(reports second) | sort -n | tail -1)
  deadline=$(( SECONDS + 240 ))
  while [ "$(reports second | sort -n | tail -1)" -lt $(( seen + 3 )) ] 2>/dev/null; do
    [ $SECONDS -lt $deadline ] || fail "second received no report past #$(( seen + 3 ))"
    kill -0 "$brick_pid" 2>/dev/null || fail "the restarted sfc-brick died"
    sleep 0.5
  done
  kill -TERM $brick_pid
  wait $brick_pid || fail "restarted sfc-brick exited $? after SIGTERM"
  all=$(cat <(reports first) <(reports second) | sort -n)
  last=$(echo "$all" | tail -1)
  missing=$(comm -23 <(seq 1 "$last" | sort) <(echo "$all" | sort -u))
  [ -z "$missing" ] || fail "sequence numbers lost across SIGKILL: $(echo $missing)"
  echo "PASS: #1-$last all arrived; $stored report(s) stored with no subscriber survived SIGKILL and were replayed"
  ;;
security)
  # DDS Security from the manifest: a station with an operator identity gets the reports; one
  # without authentication gets nothing, not even the brick's health.
  pki=$work/pki
  "$(dirname "$0")/../security/make_test_pki.sh" "$pki" > /dev/null
  {
    echo "      security: {identity_ca: $pki/identity_ca.pem, identity_certificate: $pki/brick_cert.pem,"
    echo "                 private_key: $pki/brick_key.pem, permissions_ca: $pki/permissions_ca.pem,"
    echo "                 governance: $pki/governance.p7s, permissions: $pki/brick_permissions.p7s}"
  } >> "$work/brick.yaml"
  listen_bg secure operator --identity-ca "$pki/identity_ca.pem" --identity-cert "$pki/operator_cert.pem" \
    --private-key "$pki/operator_key.pem" --permissions-ca "$pki/permissions_ca.pem" \
    --governance "$pki/governance.p7s" --permissions "$pki/operator_permissions.p7s" > /dev/null
  listen_bg plain '*' > /dev/null
  start_brick
  wait_for secure 2 240
  grep -q '"type":"health"' "$work/secure.out" || fail "no health sample reached the authenticated operator"
  kill -TERM $brick_pid
  wait $brick_pid || fail "sfc-brick exited $? after SIGTERM"
  [ ! -s "$work/plain.out" ] || fail "an unauthenticated subscriber received: $(head -c 300 "$work/plain.out")"
  echo "PASS: the authenticated operator got $(report_count secure) reports, the unauthenticated subscriber nothing"
  ;;
*) echo "unknown case $case"; exit 2 ;;
esac
