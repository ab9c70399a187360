#!/usr/bin/env bash
# Interoperability check against iniVation's reference library: our writer's AEDAT-4 files must read
# back in dv-processing 2.0.4 (Python bindings) exactly as in our reader, and the calibration files (ours,
# DV's fixture, our XML fixture) must give dv-processing the values our reader finds. Needs python3 with venv,
# JDK 17, Maven. Recordings come from src/test/resources/data and ../shared/data (see TestData); one that is
# missing is skipped with a line, unless CI=true or STEADICAM_REQUIRE_DATA=true. Fails on any difference.
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=target/dv-check
VENV=target/dv-venv
mkdir -p "$OUT"
if [ ! -x "$VENV/bin/python" ]; then
    python3 -m venv "$VENV"
fi
# pinned: the version that wrote shared/data/dv-processing-fixtures (PyPI name dv-processing, module dv_processing)
"$VENV/bin/pip" install --quiet --disable-pip-version-check "dv-processing==2.0.4"

mvn -q -B test-compile dependency:build-classpath -Dmdep.outputFile="$OUT/classpath.txt" -Dmdep.includeScope=test
java -Dsteadicam.requireData="${STEADICAM_REQUIRE_DATA:-${CI:-false}}" -cp "target/test-classes:target/classes:$(cat "$OUT/classpath.txt")" \
    io.github.imusteadicam.io.aedat4.Aedat4InteropExport "$OUT"
java -cp "target/test-classes:target/classes:$(cat "$OUT/classpath.txt")" \
    io.github.imusteadicam.io.calibration.CalibrationInteropExport "$OUT"

"$VENV/bin/python" tools/check_dv_processing.py "$OUT"/*.json
