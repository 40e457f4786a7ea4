#!/usr/bin/env bash
# `make scorm`: a SCORM 2004 (4th edition) package of an exercise set, from dist/ (make build):
# dist-scorm/quaternion-exercises.zip holds dist/ and an imsmanifest.xml whose one SCO launches
# scorm.html?set=SET&seed=SEED (web/public/scorm.js reports cmi.score.scaled,
# cmi.success_status and keeps the seed in cmi.suspend_data). Usage:
#   scripts/scorm.sh [SET] [SEED] [OUT]    e.g. scripts/scorm.sh product,axis-angle,slerp 42
set -euo pipefail
cd "$(dirname "$0")/.."
SET=${1:-product,axis-angle,rotate,between-vectors,matrix,slerp,euler,gimbal}
SEED=${2:-1}
OUT=${3:-dist-scorm/quaternion-exercises.zip}
[[ -f dist/scorm.html ]] || { echo "scorm: dist/scorm.html is missing: run make build first" >&2; exit 1; }
[[ $SET =~ ^[a-z,-]+$ ]] || { echo "scorm: the set must be type ids separated by commas, not '$SET'" >&2; exit 1; }
[[ $SEED =~ ^[0-9]{1,15}$ ]] || { echo "scorm: the seed must be a whole number, not '$SEED'" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -a dist/. "$work/"
# The service worker is for the playground's own site, not for an LMS.
rm -f "$work/sw.js" "$work"/workbox-*.js
files=$(cd "$work" && find . -type f ! -name imsmanifest.xml | sed 's|^\./||' | sort | sed 's|.*|      <file href="&"/>|')
cat > "$work/imsmanifest.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="quaternion-exercises" version="1"
  xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>Quaternion exercises</title>
      <item identifier="item-exercises" identifierref="sco">
        <title>Quaternion exercises: ${SET//,/, } (seed ${SEED})</title>
        <imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="exercises" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>0.8</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco" type="webcontent" adlcp:scormType="sco" href="scorm.html?set=${SET}&amp;seed=${SEED}">
$files
    </resource>
  </resources>
</manifest>
XML
mkdir -p "$(dirname "$OUT")"
rm -f "$OUT"
out_abs=$(cd "$(dirname "$OUT")" && pwd)/$(basename "$OUT")
(cd "$work" && zip -qr -X "$out_abs" .)
printf 'scorm: %s (%s bytes): set %s, seed %s\n' "$OUT" "$(wc -c < "$OUT")" "$SET" "$SEED"
