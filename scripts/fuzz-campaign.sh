#!/usr/bin/env bash
# Long fuzz campaign of the readers (docs/fuzzing.md): each target in turn, one core, heap capped at
# 256 MB, RUNS inputs each (default 1,000,000). Findings go to target/fuzz-findings/, the grown corpus
# to target/fuzz-corpus/, a summary line per target to target/fuzz-campaign.txt.
#   [MAX_DURATION=8m] scripts/fuzz-campaign.sh [RUNS] [TARGET...]   TARGET = [subpackage.]Class#method under io.github.imusteadicam.io,
#   e.g. Aedat2ReaderFuzzTest#read or calibration.DvCalibrationFilesFuzzTest#json
# CPU (default 0) is the core the campaign runs on: two campaigns on two cores split the targets.
# MAX_DURATION (Jazzer's duration syntax, default unlimited) stops a target early; it replaces the
# targets' short @FuzzTest(maxDuration) of the build. TIMEOUT (seconds, default 60) is how long one input
# may run before it counts as a hang: the first input also loads and instruments the reader's classes,
# which took more than 10 s under nice -n 19 on a loaded machine.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-1000000}
shift || true
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  TARGETS=(Aedat2ReaderFuzzTest#read Aedat3ReaderFuzzTest#read Aedat4ReaderFuzzTest#read
           Aedat4PacketsFuzzTest#flatBuffers Aedat4PacketsFuzzTest#lz4 Aedat4PacketsFuzzTest#zstd
           calibration.DvCalibrationFilesFuzzTest#json calibration.DvCalibrationFilesFuzzTest#xml)
fi
mvn -B -q -o test-compile dependency:build-classpath -Dmdep.outputFile=target/fuzz-classpath.txt -Dmdep.includeScope=test
CP="$PWD/target/test-classes:$PWD/target/classes:$(cat target/fuzz-classpath.txt)"
RES=src/test/resources/io/github/imusteadicam/io
mkdir -p target/fuzz-findings target/fuzz-corpus
PIN=()
if command -v taskset >/dev/null; then PIN=(taskset -c "${CPU:-0}"); fi
status=0
for t in "${TARGETS[@]}"; do
  qcls=${t%%#*}; m=${t##*#}
  cls=${qcls##*.}
  sub=""; [ "$qcls" = "$cls" ] || sub=$(echo "${qcls%.*}" | tr . /)/
  corpus=target/fuzz-corpus/$cls-$m
  mkdir -p "$corpus"
  log=target/fuzz-findings/$cls-$m.log
  start=$(date +%s)
  set +e
  "${PIN[@]}" java -Xmx256m -XX:ActiveProcessorCount=1 -XX:+UseSerialGC -cp "$CP" com.code_intelligence.jazzer.Jazzer \
    --target_class=io.github.imusteadicam.io.$qcls --target_method="$m" --trace=cov --instrumentation_excludes="com.google.common.**" --max_duration="${MAX_DURATION:-1000h}" \
    -runs="$RUNS" -timeout="${TIMEOUT:-60}" -rss_limit_mb=1024 -print_final_stats=1 \
    -artifact_prefix="target/fuzz-findings/$cls-$m-" "$corpus" "$RES/$sub${cls}Inputs/$m" >"$log" 2>&1
  rc=$?
  set -e
  secs=$(( $(date +%s) - start ))
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  peak=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  line="$t: exit $rc, $runs inputs in $secs s, peak RSS ${peak} MB, corpus $(ls "$corpus" | wc -l) files, findings $(ls target/fuzz-findings | grep -cE "^$cls-$m-(crash|timeout|oom|leak)-" || true), slow inputs (over 10 s, not findings) $(ls target/fuzz-findings | grep -c "^$cls-$m-slow-unit-" || true)"
  echo "$line" | tee -a target/fuzz-campaign.txt
  [ $rc -eq 0 ] || status=1
done
exit $status
