#!/bin/bash
# Asserts that tools/report on RUN writes report.html with a "Shear band" section whose
# inclination_deg is a number and equals (to the 5 digits the page shows) the one of
# tools/shear_band on the same run.
# Usage: check_report.sh TOOLS RUN
set -euo pipefail
tools=$1 run=$2
"$tools/report" "$run" --out "$run/post-report" > /dev/null
"$tools/shear_band" "$run" --out "$run/post-report-band" > /dev/null
/usr/bin/python3 - "$run/post-report/report.html" "$run/post-report-band/shear_band.json" <<'PY'
import json
import re
import sys

page = open(sys.argv[1], encoding="utf-8").read()
expected = json.load(open(sys.argv[2]))["inclination_deg"]
section = page.split("<h3>Shear band</h3>", 1)
if len(section) != 2:
    sys.exit(f"no Shear band section in {sys.argv[1]}")
body = section[1].split("<h3>", 1)[0]
if 'class="missing"' in body:
    sys.exit("the Shear band section says: " + re.sub("<[^>]+>", " ", body).strip())
found = re.search(r"<th>inclination_deg</th><td>([^<]+)</td>", body)
if not found:
    sys.exit("the Shear band section shows no inclination_deg")
shown = float(found.group(1))
if abs(shown - expected) > 1e-4 * abs(expected):
    sys.exit(f"report shows inclination {shown} deg, shear_band gives {expected:.5g}")
print(f"report.html: band inclination {shown} deg")
PY
