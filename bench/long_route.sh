#!/bin/sh
# Routes longer than memory (issue 12): the FRATX1 example at 40 mph over a generated FRA
# class-4 track, streamed (`frate run --stream`), the track file read through a window.
# Prints, per route, the steps, the wall time and the peak resident memory (GNU time's %M),
# then the same deck on RECSIN for as many steps as the longest route (the cost of the
# steps alone).
#   bench/long_route.sh [BUILD_DIR [MILES ...]]     (default: 10 100; 1000 takes about 30 s
#                                                    and 250 MB of disk for its track file)
set -eu
BUILD=${1:-build}
[ $# -gt 0 ] && shift
MILES=${*:-10 100}
FRATE=$BUILD/frate
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
[ -x /usr/bin/time ] || { echo "bench/long_route.sh needs GNU time (Debian package time)"; exit 1; }
printf '%-10s %10s %10s %12s %14s\n' route steps wall_s peak_rss_mb ms_per_1e5_steps
last_stoptm=0
for miles in $MILES; do
  ft=$((miles * 5280))
  "$FRATE" track random --class 4 --length-ft "$ft" --seed 1 --spacing-ft 1 --min-wavelength-ft 2 \
    --out "$WORK/route$miles.csv" >/dev/null
  # 40 mph = 58.667 ft/s; the run ends 100 ft before the route does
  stoptm=$(awk -v f="$ft" 'BEGIN { printf "%.1f", (f - 150) / (40 * 5280 / 3600) }')
  last_stoptm=$stoptm
  sed -e "s/STARTM=9.5, DELTAT=.005, STOPTM=19.0,/STARTM=0.0, DELTAT=.005, STOPTM=$stoptm,/" \
      -e "s/DEBUG=.T./DEBUG=.F./" \
      -e "s/^\\\$EXCIT/\$EXCIT\nTRACK='route$miles.csv', TSPEED=40.0,/" \
      examples/fradx1.nml > "$WORK/route$miles.nml"
  /usr/bin/time -f '%e %M' -o "$WORK/time$miles" "$FRATE" run "$WORK/route$miles.nml" --out "$WORK/out$miles" \
    --stream --quiet
  steps=$(awk -v t="$stoptm" 'BEGIN { printf "%d", t / 0.005 }')
  read -r wall rss < "$WORK/time$miles"
  awk -v m="$miles" -v s="$steps" -v w="$wall" -v r="$rss" \
    'BEGIN { printf "%-10s %10d %10.2f %12.1f %14.2f\n", m " mi", s, w, r / 1024, 1e5 * w * 1000 / s }'
  rm -rf "$WORK/route$miles.csv" "$WORK/out$miles"
done
# the same steps on RECSIN (no track file)
sed -e "s/STARTM=9.5, DELTAT=.005, STOPTM=19.0,/STARTM=0.0, DELTAT=.005, STOPTM=$last_stoptm,/" \
    -e "s/DEBUG=.T./DEBUG=.F./" examples/fradx1.nml > "$WORK/recsin.nml"
/usr/bin/time -f '%e %M' -o "$WORK/time_recsin" "$FRATE" run "$WORK/recsin.nml" --out "$WORK/out_recsin" --stream --quiet
steps=$(awk -v t="$last_stoptm" 'BEGIN { printf "%d", t / 0.005 }')
read -r wall rss < "$WORK/time_recsin"
awk -v s="$steps" -v w="$wall" -v r="$rss" \
  'BEGIN { printf "%-10s %10d %10.2f %12.1f %14.2f\n", "RECSIN", s, w, r / 1024, 1e5 * w * 1000 / s }'
