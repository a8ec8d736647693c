#!/usr/bin/env bash
# ctest install_package: the Debian package (cpack -G DEB) unpacked into a scratch root and used as an installed
# system would use it, with the checkout and the build tree hidden (a tmpfs over each, in a mount namespace of
# its own) and no network but loopback: pogo sim, pogo sweep, pogo launch of the shipped emulator graph and pogo
# mission, from a folder of no importance. What it checks: no binary needs the checkout, the deploy files are
# found beside the installed binaries, recordings go to ./runs of the working directory.
#   test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd -P)"
source_dir="$(cd "$2" && pwd -P)"
# Outside the checkout and the build tree, which the installed system below does not see.
work="$(mktemp -d /tmp/pogo-install.XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/package" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; fail "cpack"; }
deb="$(ls "$work"/package/pogodrone_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes; Depends: $depends"
grep -q "libfastrtps" <<<"$depends" || fail "the package does not depend on Fast DDS: $depends"
dpkg-deb -x "$deb" "$work/root"
for exe in pogo pogo-emulator pogo-mocap-bridge pogo-estimator pogo-controller pogo-radio-bridge pogo-recorder; do
  [ -x "$work/root/usr/bin/$exe" ] || fail "$exe is not in /usr/bin of the package"
done
[ -f "$work/root/usr/share/pogodrone/deploy/emulator.yaml" ] || fail "no deploy files in /usr/share/pogodrone/deploy"
[ ! -e "$work/root/usr/share/pogodrone/deploy/pogo" ] || fail "the checkout's driver script is in the package"
if grep -rlF "$source_dir" "$work/root" >"$work/paths.txt"; then fail "files that name the checkout: $(tr '\n' ' ' <"$work/paths.txt")"; fi

# The installed system: everything below runs with the checkout and the build tree out of sight.
cat >"$work/installed.sh" <<'INNER'
set -euo pipefail
root="$1"; hide_source="$2"; hide_build="$3"; place="$4"
ip link set lo up
mount -t tmpfs tmpfs "$hide_source"
case "$hide_build" in "$hide_source"/*) ;; *) mount -t tmpfs tmpfs "$hide_build" ;; esac
[ ! -e "$hide_source/CMakeLists.txt" ] && [ ! -e "$hide_build/CMakeCache.txt" ] || { echo "the checkout is still visible" >&2; exit 1; }
export PATH="$root/usr/bin:/usr/bin:/bin"
unset POGO_DEPLOY_DIR POGO_DDS_PROFILES POGO_PARAMS_DIR POGO_RUNS_DIR
mkdir -p "$place" && cd "$place"
pogo sim --model 3d --mode bounce --t-final 4 >sim.json
echo "pogo sim: $(head -c 160 sim.json)"
pogo sweep --factor spring --runs 1 --threads 1 --out sweep --no-plots >sweep.log 2>&1
echo "pogo sweep: $(ls sweep | wc -l) files in ./sweep"
export POGO_RUN_NAME=installed
pogo launch "$root/usr/share/pogodrone/deploy/emulator.yaml" --domain 61 --color never >graph.log 2>&1 &
launch=$!
ok=0
pogo mission --domain 61 --bounces 2 --hover-s 3 --timeout 90 --stall 10 >mission.out 2>mission.log || ok=1
kill -INT $launch 2>/dev/null || true
wait $launch || true
echo "pogo mission: $(tail -1 mission.out)"
[ $ok -eq 0 ] || { tail -n 20 mission.log graph.log >&2; exit 1; }
[ -f runs/installed.mcap ] || { echo "no recording in ./runs" >&2; ls -R . >&2; exit 1; }
echo "recording: ./runs/installed.mcap, $(stat -c %s runs/installed.mcap) bytes"
INNER
unshare --user --map-root-user --mount --net bash "$work/installed.sh" "$work/root" "$source_dir" "$build" "$work/elsewhere"
echo "installed package: pogo sim, sweep, launch and mission ran with the checkout hidden"
