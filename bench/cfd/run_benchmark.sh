#!/bin/bash
# CFD benchmark on a ~176k-tet projectile mesh (Mach 3, alpha 2 deg): for flexflight-cfd and
# OpenFOAM's rhoCentralFoam on the same mesh and free stream,
#  - microseconds per cell per iteration (per time step for rhoCentralFoam) on 1 and 2 threads
#    (2 MPI ranks for OpenFOAM), median of REPEATS short runs, alternating thread counts;
#  - iterations and wall time until CX, CN and Cm stay within 0.1 % of their final values (see
#    converged_time.py), on 2 threads / 2 ranks.
# Geometry (GEO): projectile (projectile.geo, blunt base, default) or projectile_sting
# (projectile_sting.geo: the cylinder goes on to the outflow, no base wake).
# Writes <work dir>/report.csv and report.txt.
# Usage: run_benchmark.sh <flexflight-cfd> <work dir> [rhoCentralFoam budget s] [our iterations]
# Environment: GEO; REPEATS (timing repeats, 5); PARTS ("ours foam": which code to run; a work
# folder may be filled by two runs, one per part, at the same time); FOAM_ONLY=1 is PARTS=foam.
set -euo pipefail
EXE=$(realpath "$1"); WORK=$2; FOAM_BUDGET=${3:-1800}; OUR_ITERS=${4:-3000}
REPEATS=${REPEATS:-5}
GEO=${GEO:-projectile}
PARTS=${PARTS:-ours foam}
[ "${FOAM_ONLY:-0}" = 1 ] && PARTS=foam
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$WORK"; cd "$WORK"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a load.txt
[ -s projectile.msh ] || gmsh -3 "$HERE/$GEO.geo" -format msh41 -bin -o projectile.msh > gmsh.log 2>&1
# Free stream (same for both codes): Mach 3, alpha 2 deg, 101325 Pa, 288.15 K, air R = 287.058.
read -r RHO V UX UZ < <(python3 -c "
import math; R=8314.47/28.9645; g=1.4; p=101325.; T=288.15; a=math.radians(2)
V=3*math.sqrt(g*R*T); print(p/(R*T), V, V*math.cos(a), V*math.sin(a))")
cat > projectile.cfg <<CFG
mesh = projectile.msh
mach = 3
alpha = 2
pressure = 101325
temperature = 288.15
gas_constant = 287.0576
ref_area = 0.785398
ref_length = 1
moment_center = 5 0 0
# The solver's defaults (node-based Green-Gauss gradients, Venkatakrishnan's limiter with its
# default K, permanent first-order holds) but for the CFL ramp. BENCH_KEYS (lines "key = value")
# are appended, e.g. the configuration of earlier results:
# BENCH_KEYS=$'gradient = green_gauss\nsteady_hold = renewed\nvenkat_k = 1'.
cfl = 40
cfl_start = 2
# Run all iterations (the 0.1 % criterion needs 25 % more wall time after the forces settled).
residual_drop = 14
write_vtk = false
output = projectile
${BENCH_KEYS:-}
CFG
echo "$GEO" > geometry.txt
if [[ " $PARTS " == *" ours "* ]]; then
# Timing: short runs on 1 and 2 threads.
for r in $(seq "$REPEATS"); do
  for t in 1 2; do
    "$EXE" projectile.cfg -t $t -s max_iterations=60 -s output=time_t${t}_$r > time_t${t}_$r.log
  done
done
# Convergence on 2 threads.
start=$(date +%s.%N)
"$EXE" projectile.cfg -t 2 -s max_iterations="$OUR_ITERS" > converge.log
echo "flexflight-cfd total wall (mesh read, run, output): $(python3 -c "print($(date +%s.%N) - $start)") s" >> load.txt
# The same at first order (for reference: more dissipative, converges where the wake does not).
# Its volume solution can be rhoCentralFoam's initial field (FOAM_INIT=ours).
"$EXE" projectile.cfg -t 2 -s order=1 -s max_iterations="$OUR_ITERS" -s output=projectile_o1 \
  -s write_vtk=true > converge_o1.log
fi

if [[ " $PARTS " != *" foam "* ]]; then
  python3 "$HERE/converged_time.py" "$WORK" | tee report.txt
  exit 0
fi
if ! command -v rhoCentralFoam > /dev/null; then
  echo "rhoCentralFoam: not installed (Debian package openfoam)" | tee foam_missing.txt
  python3 "$HERE/converged_time.py" "$WORK" | tee report.txt
  exit 0
fi
set +u
# shellcheck disable=SC1091
# (sourced from a function: OpenFOAM's bashrc reads its own arguments, and at the top level it
# would see this script's, and try to source the flexflight-cfd binary given as an absolute path)
foam_env() { source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1; }
[ -z "${WM_PROJECT_DIR:-}" ] && [ -f /usr/share/openfoam/etc/bashrc ] && foam_env
set -u
MPIRUN="mpirun -np 2 --oversubscribe"; [ "$(id -u)" = 0 ] && MPIRUN="$MPIRUN --allow-run-as-root"
[ -s projectile22.msh ] || gmsh projectile.msh -save -format msh22 -o projectile22.msh > gmsh22.log 2>&1  # the same mesh
make_case() {  # make_case <dir> <endTime>
  rm -rf "$1" && cp -r "$HERE/foam_case" "$1" && mkdir -p "$1/0"
  (cd "$1"
   gmshToFoam ../projectile22.msh > gmshToFoam.log 2>&1
   foamDictionary -entry entry0/wall/type -set wall constant/polyMesh/boundary > /dev/null
   for f in p T U; do
     case $f in
       p) dim="[1 -1 -2 0 0 0 0]"; cls=volScalarField; val="uniform 101325"; wall="zeroGradient";;
       T) dim="[0 0 0 1 0 0 0]"; cls=volScalarField; val="uniform 288.15"; wall="zeroGradient";;
       U) dim="[0 1 -1 0 0 0 0]"; cls=volVectorField; val="uniform ($UX 0 $UZ)"; wall="slip";;
     esac
     cat > 0/$f <<FIELD
FoamFile { version 2.0; format ascii; class $cls; object $f; }
dimensions $dim;
internalField $val;
boundaryField {
  farfield { type inletOutlet; inletValue $val; value $val; }
  wall { type $wall; }
}
FIELD
   done
   # FOAM_INIT=ours: start from our first-order steady solution (foam_init.py matches the cells
   # by centroid) instead of the free stream.
   if [ "${FOAM_INIT:-}" = ours ]; then
     postProcess -func writeCellCentres -time 0 > writeCellCentres.log 2>&1
     python3 "$HERE/foam_init.py" ../projectile_o1.vtu . 287.0576 > foam_init.log
     rm -f 0/C 0/Cx 0/Cy 0/Cz
   fi
   foamDictionary -entry endTime -set "$2" system/controlDict > /dev/null
   foamDictionary -entry functions/forceCoeffs/magUInf -set "$V" system/controlDict > /dev/null
   foamDictionary -entry functions/forceCoeffs/rhoInf -set "$RHO" system/controlDict > /dev/null
   checkMesh > checkMesh.log 2>&1 || true
   decomposePar -force > decomposePar.log 2>&1 || { echo "decomposePar failed: $1"; exit 1; })
}
# Timing: 1 process and 2 MPI ranks, a fixed simulated time (about 70 steps at maxCo 0.5).
for r in $(seq "$REPEATS"); do
  make_case foam_time 1e-4
  (cd foam_time && rhoCentralFoam > ../foam_time_t1_$r.log 2>&1 || true)
  (cd foam_time && $MPIRUN rhoCentralFoam -parallel > ../foam_time_t2_$r.log 2>&1 || true)
done
# Convergence on 2 ranks within the budget.
make_case foam 10
(cd foam && timeout "$FOAM_BUDGET" $MPIRUN rhoCentralFoam -parallel > rhoCentralFoam.log 2>&1 || true)
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a load.txt
python3 "$HERE/converged_time.py" "$WORK" | tee report.txt
