#!/usr/bin/env bash
# The flexible-missile case with the Flow FMU's CFD (README.md, "model = cfd"): rigid, flexible and
# rigid_bw through the same SSPs as the strip model, swapped to model = cfd by cfd.ssv, over STOP
# seconds of flight; then the pitch and yaw periods of every run (cfd and strip) fitted over the
# same window (cfd_periods.py); and, as an independent estimate of the elastic effect, the
# quasi-static pitch stiffness with and without the elastic modes from steady solutions of the same
# Flow FMU with the same settings (cfd_static_aeroelastic.py).
#
#   examples/flexible_missile/run_cfd_validation.sh [BUILD_DIR] [OUT_DIR]
#   environment:
#     SCHEME    first (default): first order on the shipped 46k-cell mesh, 20 LU-SGS sub-iterations
#               a step (~20 min on 2 cores); second: second order on the refined family's coarsest
#               mesh (missile_cfd.geo -setnumber family 1, s = MESH_S, made here by gmsh), the
#               steady start to 6 orders (1500 iterations at most) and every step by Newton-Krylov
#               to 2 orders (30 sub-iterations at most; ~65 min on 2 cores: README.md)
#     STOP (0.40 s), STEP (1e-3 s first, 2e-3 s second), CASES ("rigid flexible rigid_bw"),
#     PARALLEL (1: the CFD runs side by side with one CFD thread each, the default of first;
#               0: one after the other with two, the default of second),
#     STATIC (1: the quasi-static analysis; 0: skip it), MESH_S (1), GMSH (gmsh),
#     PYTHON (/usr/bin/python3, needs numpy and scipy),
#     REUSE (1: keep the runs already in OUT_DIR, only analyse them again)
#
# A flexible run that inverts a cell stops with the mesh-motion error naming the cell and the
# step (exit 5), so a completed run had no inverted cell. Exit code: 0 when every CFD run
# completed and, for both models, the coupled rigid period (of alpha) is within 3 % of the pitch
# stiffness's 2 pi sqrt(Iyy / -M_a) and the coupled period ratio flexible / rigid agrees with the
# quasi-static ratio sqrt(Cm_a / Cm_a,elastic) within 0.03; 1 otherwise. Whether each of the
# paper's findings holds (flexible period longer; rigid_bw's period closer to the flexible one
# than the rigid one; the aerodynamic centre forward, the static margin smaller; steady states
# alike) is printed, not required (README.md gives it for both schemes).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
out=${2:-cfd_validation}
scheme=${SCHEME:-first}
stop=${STOP:-0.40}
cases=${CASES:-rigid flexible rigid_bw}
static=${STATIC:-1}
python=${PYTHON:-/usr/bin/python3}
ff=$build/master/flexflight
ssp=$build/examples/flexible_missile
case $scheme in
  first) step=${STEP:-1e-3}; parallel=${PARALLEL:-1}; settings=() ;;
  second) step=${STEP:-2e-3}; parallel=${PARALLEL:-0}
    settings=(cfd_order=2 cfd_predictor=1 cfd_krylov_vectors=10 cfd_krylov_cfl=2000 cfd_inner_iterations=30
              cfd_inner_drop=2 cfd_steady_iterations=1500 cfd_steady_drop=6) ;;
  *) echo "run_cfd_validation.sh: SCHEME must be first or second, not '$scheme'" >&2; exit 1 ;;
esac
for c in $cases; do
  [[ -e $ssp/$c.ssp ]] || { echo "run_cfd_validation.sh: $ssp/$c.ssp is missing (build the flexible_missile ssps)" >&2; exit 1; }
done
[[ -e $ff ]] || { echo "run_cfd_validation.sh: $ff is missing (build flexflight)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
threads=2
[[ $parallel == 1 ]] && threads=1
if [[ $scheme == second ]]; then
  mesh=$out/missile_cfd_family1_s${MESH_S:-1}.msh
  if [[ ! -s $mesh ]]; then
    "${GMSH:-gmsh}" -3 "$here/missile_cfd.geo" -setnumber family 1 -setnumber s "${MESH_S:-1}" \
      -format msh41 -bin -nt 1 -o "$mesh" > "$mesh.log" 2>&1 ||
      { echo "run_cfd_validation.sh: gmsh failed on $here/missile_cfd.geo (log: $mesh.log)" >&2; exit 1; }
  fi
fi
flow_set=() static_set=()
# The static solutions' steady starts by LU-SGS alone (the same discrete equations, converged to
# 6 orders): with Newton-Krylov the first of them, at alpha = -1 deg, had not converged after
# 20 min (README.md, "Second order with converged steps").
for kv in "${settings[@]}"; do
  flow_set+=(--set "flow.$kv")
  [[ $kv == cfd_krylov_* ]] || static_set+=(--set "$kv")
done
[[ $scheme == second ]] && static_set+=(--set cfd_krylov_vectors=0)
[[ -n ${mesh:-} ]] && flow_set+=(--set "flow.mesh_file=$mesh") && static_set+=(--mesh "$mesh")

run_cfd() {  # case
  local t0=$SECONDS
  set +e
  "$ff" run "$ssp/$1.ssp" --parameters "$here/cfd.ssv" --set flow.cfd_threads=$threads \
    "${flow_set[@]}" --log-level info --step "$step" --stop "$stop" --every 1 --no-progress -o "$out/cfd_$1.csv" > "$out/cfd_$1.log" 2>&1
  echo $? > "$out/cfd_$1.rc"
  set -e
  echo "cfd $1: exit $(cat "$out/cfd_$1.rc") after $((SECONDS - t0)) s"
}

if [[ ${REUSE:-0} != 1 ]]; then
  echo "SCHEME=$scheme: CFD runs ($cases) to t = $stop s, step $step s (started $(date -u +%H:%M:%S) UTC; log and CSV in $out/)"
  start=$SECONDS
  for c in $cases; do
    if [[ $parallel == 1 ]]; then run_cfd "$c" & else run_cfd "$c"; fi
  done
  wait
  echo "wall time of the CFD runs: $((SECONDS - start)) s"
  for c in $cases; do
    "$ff" run "$ssp/$c.ssp" --step "$step" --stop "$stop" --every 1 --no-progress \
      -o "$out/strip_$c.csv" > "$out/strip_$c.log" 2>&1
  done
fi

ok=1
for c in $cases; do
  rc=$(cat "$out/cfd_$c.rc")
  if [[ $rc != 0 ]]; then
    ok=0
    echo "cfd $c FAILED (exit $rc):"
    tail -n 3 "$out/cfd_$c.log"
    continue
  fi
  # "flow: N doStep, X s (...)", the initialization line of the master's summary and the Flow
  # FMU's cost of a physical step by part.
  awk -v c="$c" '/^  flow: / { printf "cfd %s: Flow %s doStep in %s s = %.3f s per physical step\n", c, $2, $4, $4 / $2 }
                 /^  initialization: / { printf "cfd %s: initialization (steady flow) %s s\n", c, $(NF-1) }
                 /logInfo: CFD: / { sub(/.*logInfo: /, ""); printf "cfd %s: %s\n", c, $0 }' \
    "$out/cfd_$c.log"
done
[[ $ok == 1 ]] || exit 1

"$python" - "$out" $cases <<'PY'
import csv, sys
out = sys.argv[1]
for case in sys.argv[2:]:
    rows = list(csv.reader(open(f"{out}/cfd_{case}.csv")))
    h, data = rows[0], rows[1:]
    col = lambda n: [float(r[h.index(n)]) for r in data]
    inner = col("flow.cfd_inner_used")[1:]
    print(f"cfd {case}: {int(col('flow.cfd_cells')[0])} cells, {len(data) - 1} steps, "
          f"sub-iterations per step {min(inner):.0f}..{max(inner):.0f} (mean {sum(inner) / len(inner):.1f}), "
          f"{col('flow.cfd_unconverged_steps')[-1]:.0f} short of the inner tolerance, "
          f"speed at the end {col('body.v_B[1]')[-1]:.3f} m/s")
    if case == "flexible":
        peak = {i: max(abs(v) for v in col(f"modal.modal.q[{i}]")) for i in range(1, 17)}
        print("cfd flexible: peak |q_i| " + " ".join(f"{peak[i]:.2e}" for i in range(1, 17)))
PY

runs=()
for c in $cases; do runs+=("cfd_$c=$out/cfd_$c.csv"); done
for c in $cases; do runs+=("strip_$c=$out/strip_$c.csv"); done
"$python" "$here/cfd_periods.py" "${runs[@]}" --plot "$out/missile_cfd_angles.png" | tee "$out/periods.csv"
if [[ $static == 1 ]]; then
  echo "quasi-static, model = cfd:"
  "$python" "$here/cfd_static_aeroelastic.py" "$build" --model cfd --set cfd_threads=2 \
    "${static_set[@]}" | tee "$out/static_cfd.txt"
  echo "quasi-static, model = strip:"
  "$python" "$here/cfd_static_aeroelastic.py" "$build" --model strip | tee "$out/static_strip.txt"
fi
"$python" - "$out" "$static" $cases <<'PY'
import csv, sys
out, static, cases = sys.argv[1], sys.argv[2] == "1", sys.argv[3:]
rows = [r for r in csv.reader(open(f"{out}/periods.csv")) if len(r) == 10 and r[0] != "run"]
T = {(r[0], r[1]): float(r[2]) for r in rows}
trend = {(r[0], r[1]): float(r[8]) for r in rows}
ok = True
for model in ("cfd", "strip"):
    st = None
    if static:
        text = open(f"{out}/static_{model}.txt").read()
        st = {"ratio": float(text.split()[-1]),
              "t_stiff": float(text.split("sqrt(Iyy / -M_a): rigid ")[1].split()[0]),
              "x_ac": float(text.split("x_ac ")[1].split()[0]),
              "x_ac_el": float(text.split("x_ac (rigid CN_a) ")[1].split()[0])}
    if "rigid" in cases and st:
        t_rigid = T[(model + "_rigid", "alpha")]
        print(f"{model}: coupled rigid period {t_rigid:.5f} s, from the pitch stiffness {st['t_stiff']:.5f} s "
              f"({100 * (t_rigid / st['t_stiff'] - 1):+.2f} %)")
        if abs(t_rigid / st["t_stiff"] - 1) > 0.03:
            ok = False
            print(f"{model}: the coupled rigid period differs from the pitch stiffness's by more than 3 %")
    if not {"rigid", "flexible"} <= set(cases):
        continue
    f1 = True
    for sig in ("alpha", "beta"):
        tr, tf = T[(model + "_rigid", sig)], T[(model + "_flexible", sig)]
        print(f"{model} {sig}: rigid {tr:.5f} s, flexible {tf:.5f} s, flexible - rigid "
              f"{tf - tr:+.5f} s ({100 * (tf / tr - 1):+.2f} %)"
              + (f"; quasi-static ratio {st['ratio']:.4f}" if st else ""))
        f1 = f1 and tf > tr
    if st and abs(T[(model + "_flexible", "alpha")] / T[(model + "_rigid", "alpha")] - st["ratio"]) > 0.03:
        ok = False
        print(f"{model}: the coupled period ratio differs from the quasi-static one by more than 0.03")
    print(f"{model}: finding 1 (flexible period longer, alpha and beta): " + ("holds" if f1 else "does NOT hold"))
    if "rigid_bw" in cases:
        f2 = True
        for sig in ("alpha", "beta"):
            tr, tf, tb = (T[(model + c, sig)] for c in ("_rigid", "_flexible", "_rigid_bw"))
            print(f"{model} {sig}: rigid_bw {tb:.5f} s ({100 * (tb / tr - 1):+.2f} % against rigid); "
                  f"|T_bw - T_flex| {abs(tb - tf):.5f} s, |T_rigid - T_flex| {abs(tr - tf):.5f} s")
            f2 = f2 and abs(tb - tf) < abs(tr - tf)
        print(f"{model}: finding 2 (rigid_bw's period closer to the flexible one): "
              + ("holds" if f2 else "does NOT hold"))
    if st:
        shift = 1e3 * (st["x_ac_el"] - st["x_ac"])
        x_cg = {"rigid": 1.98, "rigid_bw": 2.00}
        print(f"{model}: quasi-static aerodynamic centre {st['x_ac']:.4f} m rigid, {st['x_ac_el']:.4f} m "
              f"elastic ({abs(shift):.1f} mm {'forward' if shift < 0 else 'aft'}); static margin "
              f"x_ac - x_cg {st['x_ac'] - x_cg['rigid']:.4f} m rigid, {st['x_ac_el'] - x_cg['rigid']:.4f} m "
              f"elastic, {st['x_ac'] - x_cg['rigid_bw']:.4f} m rigid_bw")
        print(f"{model}: finding 3 (aerodynamic centre forward, static margin smaller): "
              + ("holds" if shift < 0 else "does NOT hold"))
    base = trend[(model + "_rigid", "alpha")], trend[(model + "_rigid", "beta")]
    for c in cases:
        if c == "rigid":
            continue
        a, b = trend[(f"{model}_{c}", "alpha")], trend[(f"{model}_{c}", "beta")]
        print(f"{model} {c}: mean alpha, beta at the window's end (the fit's trend) {a:.4f}, {b:.4f} deg "
              f"against rigid {base[0]:.4f}, {base[1]:.4f} deg")
sys.exit(0 if ok else 1)
PY
