#!/usr/bin/env bash
# The FMUs' Windows and aarch64 binaries run from outside, against linux64.
#
# One C master (fmi2cs.c), built natively, with mingw-w64 and with the
# aarch64 gcc, runs each FMU's binary from the unzipped archive on one
# maneuver: linux64 natively (the reference), win64 under wine, aarch64
# under qemu-user. Every output must equal the linux64 run's to 1e-9
# relative (compare.py). Needs the FMUs in target/fmu/ and
# target/fmu/aarch64/ and the maneuver in target/data/ (tests/run.sh
# makes both) and Debian's gcc-mingw-w64-x86-64, gcc-aarch64-linux-gnu,
# libc6-dev-arm64-cross, wine64 and qemu-user-static (.ci/run installs them).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

# One maneuver, 2000 steps of 1 ms on the master's floating-point grid
# (whose last step is OMSimulator's remainder of about 1e-13 s): the load
# ramp and the steering step at 1 s, and an FMU-state replay at 1 s,
# while wine and qemu stay within seconds.
MANEUVER=target/data/step_steer_1.csv
H=1e-3
STOP=2.0
RTOL=1e-9

work=target/cross
rm -rf "$work/bin" "$work/fmu" "$work/out"
mkdir -p "$work/bin/linux64" "$work/bin/win64" "$work/bin/aarch64" "$work/fmu" "$work/out"

cflags=(-std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off)
gcc "${cflags[@]}" -o "$work/bin/linux64/fmi2cs" tests/cross/fmi2cs.c -ldl
aarch64-linux-gnu-gcc "${cflags[@]}" -o "$work/bin/aarch64/fmi2cs" tests/cross/fmi2cs.c -ldl
x86_64-w64-mingw32-gcc "${cflags[@]}" -static -o "$work/bin/win64/fmi2cs.exe" tests/cross/fmi2cs.c
x86_64-w64-mingw32-gcc -O2 -Wall -Wextra -Werror -shared \
    -o "$work/bin/win64/bcryptprimitives.dll" tests/cross/bcryptprimitives.c -lbcrypt

# Debian's wine64 keeps its loader in Wine's library folder, not on PATH.
wine="$(dpkg -L wine64 | grep -m1 '/wine64$')"
export WINEPREFIX="$PWD/$work/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
if [ ! -d "$WINEPREFIX/drive_c/windows/system32" ]; then
    "$wine" wineboot --init >/dev/null 2>&1 || true
fi
# The test-only ProcessPrng stand-in goes where Windows keeps the real DLL,
# in this prefix only; it is never part of an FMU.
cp "$work/bin/win64/bcryptprimitives.dll" "$WINEPREFIX/drive_c/windows/system32/"

sysroot=/usr/aarch64-linux-gnu
status=0
for fmu in target/fmu/*.fmu; do
    id="$(basename "$fmu" .fmu)"
    if unzip -Z1 "$fmu" | grep -qi bcryptprimitives; then
        echo "$fmu ships the test-only bcryptprimitives.dll"
        status=1
    fi
    # A space in the folder: the resource URI is percent-encoded (file:///Z:/…%20… under wine).
    unzip -q -o "$fmu" -d "$work/fmu/$id unzipped"
    unzip -q -o "target/fmu/aarch64/$id.fmu" -d "$work/fmu/$id-aarch64 unzipped"
    out="$work/out/$id"
    for run in linux64 win64 aarch64; do
        start=$(date +%s%N)
        case "$run" in
            linux64) "$work/bin/linux64/fmi2cs" "$work/fmu/$id unzipped" "$MANEUVER" "$out.linux64.csv" "$H" "$STOP" ;;
            # Relative paths: wine maps the working directory to a drive, the master makes them absolute.
            win64) "$wine" "$work/bin/win64/fmi2cs.exe" "$work/fmu/$id unzipped" "$MANEUVER" "$out.win64.csv" "$H" "$STOP" ;;
            aarch64) qemu-aarch64-static -L "$sysroot" "$work/bin/aarch64/fmi2cs" \
                "$work/fmu/$id-aarch64 unzipped" "$MANEUVER" "$out.aarch64.csv" "$H" "$STOP" ;;
        esac
        echo "cross: $id on $run took $(( ($(date +%s%N) - start) / 1000000 )) ms"
    done
    python3 tests/cross/compare.py "$RTOL" "$out.linux64.csv" "$out.win64.csv" "$out.aarch64.csv" || status=1
done
# The master is strict: a refused input (NaN, fmi2Error) must stop it
# with exit code 1, naming the call and the status.
nan="$work/out/nan.csv"
{ head -n 2 "$MANEUVER"; echo "0.001,nan,0,0,0,0,0,0"; } > "$nan"
if "$work/bin/linux64/fmi2cs" "$work/fmu/WishbonePhysics unzipped" "$nan" "$work/out/nan.out.csv" "$H" 0.002 \
        2> "$work/out/nan.log"; then
    echo "cross: fmi2cs went on after a NaN input"
    status=1
elif ! grep -q "error: fmi2SetReal at t = 0.001 returned fmi2Error" "$work/out/nan.log"; then
    echo "cross: fmi2cs stopped without naming the call and status:"; cat "$work/out/nan.log"
    status=1
fi
exit "$status"
