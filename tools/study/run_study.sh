#!/bin/bash
# The sweeps of the founding study (docs/study_tools.md), each one `crater sweep` of
# examples/steel_on_edm3.toml into its own directory under the output root:
#
#   fig7_ppd         (a) speed x steel {EPP, JC} x graphite {Yg1, Yg2}            (figures 6, 7)
#   fig8_crater_pl   (b) speed x steel {JC, EPP} x P_l {140, 150, 200} MPa, Yg1, eps_g 10 %
#                        (figure 8)
#   fig9_crater_epsg (c) speed x eps_g {10, 50 %} x P_l {140, 150} MPa, JC + Yg1   (figure 9)
#   fig10_damage     (d) 2685 m/s, eps_g {10, 50 %}, P_l 150 MPa, JC + Yg1, to 12 us (figure 10)
#
# Resumable: rerun the same command and each sweep carries on where it stopped (crater sweep
# refuses a directory whose definition differs, so the default root names the cell size and end).
# A sweep in which some runs failed (exit 1) does not stop the others; bad input (exit 2) or an
# interrupt (130) does.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: tools/study/run_study.sh [options]
  --cell-size H       fine cell size, m (default 25e-6; the paper's is 12.5e-6)
  --end T             time.end of sweeps a-c, s (default 15e-6, the deck's)
  --fig10-end T       time.end of sweep d, s (default 12e-6: figure 10 is 12 us after impact)
  --jobs N            runs at a time (default 2)
  --out DIR           output root (default out/study/h<H>_t<T>)
  --crater PATH       the crater executable (default $CRATER, else build/release/crater,
                      else build-h/crater)
  --velocities LIST   comma-separated impact speeds, m/s (default 1100,...,4500: 11 speeds)
  --only LIST         sweeps to run, comma-separated from a,b,c,d (default a,b,c,d)
  --set KEY=VALUE     an extra override for every run (repeatable)
  --dry-run           print the crater sweep commands, run nothing
EOF
}

cell_size=25e-6
end_time=15e-6
fig10_end=12e-6
jobs=2
out=""
crater="${CRATER:-}"
velocities=1100,1500,1800,2000,2300,2685,3000,3200,3500,4000,4500
only=a,b,c,d
dry_run=0
extra_sets=()

while [[ $# -gt 0 ]]; do
  case "$1" in
    --cell-size) cell_size="$2"; shift 2 ;;
    --end) end_time="$2"; shift 2 ;;
    --fig10-end) fig10_end="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --crater) crater="$2"; shift 2 ;;
    --velocities) velocities="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --set) extra_sets+=(--set "$2"); shift 2 ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "run_study.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
deck="$repo/examples/steel_on_edm3.toml"
if [[ -z "$crater" ]]; then
  for candidate in "$repo/build/release/crater" "$repo/build-h/crater"; do
    if [[ -x "$candidate" ]]; then crater="$candidate"; break; fi
  done
fi
if [[ $dry_run -eq 0 && ! -x "$crater" ]]; then
  echo "run_study.sh: no crater executable (build it, or give --crater PATH or \$CRATER)" >&2
  exit 2
fi
for sweep in ${only//,/ }; do
  case "$sweep" in a | b | c | d) ;; *)
    echo "run_study.sh: --only $only: unknown sweep '$sweep', allowed a, b, c, d" >&2
    exit 2 ;;
  esac
done
[[ -n "$out" ]] || out="out/study/h${cell_size}_t${end_time}"

speed=objects.projectile.speed
steel=objects.projectile.material
graphite=objects.target.material
p_l=materials.edm3_yg1.porosity.P_l
eps_g=materials.edm3_yg1.porosity.eps_g
# Sweeps a-c need only the final state: snapshots at the start and the end (interval 0) keep a
# 12.5 um run's output to two snapshots instead of sixteen.
common=(--set "mesh.cell_size=$cell_size" "${extra_sets[@]}")
final_only=(--set "time.end=$end_time" --set output.snapshot_interval=0)

status=0
sweep() { # sweep NAME ARGS...: one crater sweep into $out/NAME
  local name="$1"
  shift
  local cmd=("$crater" sweep "$deck" "$@" "${common[@]}" --jobs "$jobs" -o "$out/$name")
  if [[ $dry_run -eq 1 ]]; then
    printf '%q ' "${cmd[@]}"
    printf '\n'
    return
  fi
  mkdir -p "$out"
  echo "run_study.sh: sweep $name" >&2
  local rc=0
  "${cmd[@]}" || rc=$?
  case $rc in
    0) ;;
    1) echo "run_study.sh: sweep $name: some runs failed (see $out/$name/results.csv)" >&2
       status=1 ;;
    *) echo "run_study.sh: sweep $name stopped with exit status $rc" >&2
       exit "$rc" ;;
  esac
}

for s in ${only//,/ }; do
  case "$s" in
    a) sweep fig7_ppd --param "$speed=$velocities" \
         --param "$steel=steel_52100_epp,steel_52100_jc" \
         --param "$graphite=edm3_yg1,edm3_yg2" "${final_only[@]}" ;;
    b) sweep fig8_crater_pl --param "$speed=$velocities" \
         --param "$steel=steel_52100_jc,steel_52100_epp" \
         --param "$p_l=140e6,150e6,200e6" --set "$graphite=edm3_yg1" --set "$eps_g=0.1" \
         "${final_only[@]}" ;;
    c) sweep fig9_crater_epsg --param "$speed=$velocities" --param "$eps_g=0.1,0.5" \
         --param "$p_l=140e6,150e6" --set "$steel=steel_52100_jc" --set "$graphite=edm3_yg1" \
         "${final_only[@]}" ;;
    d) sweep fig10_damage --param "$eps_g=0.1,0.5" --set "$speed=2685" \
         --set "$steel=steel_52100_jc" --set "$graphite=edm3_yg1" --set "$p_l=150e6" \
         --set "time.end=$fig10_end" \
         --set output.snapshot_interval=1e-6 ;;
  esac
done
[[ $dry_run -eq 1 ]] || echo "run_study.sh: done; figures: tools/study/figures.py $out" >&2
exit $status
