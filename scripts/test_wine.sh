#!/usr/bin/env bash
# The FMU's win64 binary under wine (scripts/test.sh calls this after packaging):
#   1. the project's C importer tests/c/loader.c, built with mingw over a dlfcn shim, on the
#      HypersonicVehicle.dll of the packaged FMU, with the resource URI in each drive-letter form
#      importers pass (file:///Z:/..., file:/Z:/..., file://localhost/Z:/...), percent-encoded;
#   2. a short scenario (tests/wine/scenario.c) run by the FMU's linux64 .so natively and by its
#      win64 .dll under wine, compared to 1e-9 relative (tests/wine/compare_traces.py);
#   3. the Rust FMI API tests (tests/fmi_api.rs, tests/fmi3_api.rs) cross-compiled for
#      x86_64-pc-windows-gnu and run by cargo through wine;
#   4. the FMI 3.0 C importer tests/c/fmi3_loader.c on the HypersonicVehicle.dll of the FMI 3.0
#      FMU (dist/fmi3/HypersonicVehicle.fmu, or the second argument).
# Wine 8.0 (Debian 12) lacks bcryptprimitives.dll, which Rust's std imports (Windows 10 and later
# have it): a stub built here from tests/wine/bcryptprimitives.c is put on the wine processes' DLL
# search path. It is test infrastructure only and never enters the FMU.
#
#   scripts/test_wine.sh [path/to/HypersonicVehicle.fmu [path/to/fmi3/HypersonicVehicle.fmu]]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
target=x86_64-pc-windows-gnu
fmu=$(realpath "${1:-dist/HypersonicVehicle.fmu}")
fmu3=$(realpath "${2:-dist/fmi3/HypersonicVehicle.fmu}")
py=.venv/bin/python
[ -x "$py" ] || py=python3

die() { echo "test_wine: $*" >&2; exit 1; }
wine=$(command -v wine64 || true)
[ -n "$wine" ] || wine=/usr/lib/wine/wine64 # Debian's wine64 package has no wrapper in PATH
[ -x "$wine" ] || die "wine64 not found (Debian package wine64; scripts/setup_venv.sh installs it)"
wineserver=$(command -v wineserver || echo /usr/lib/wine/wineserver64)
mingw=x86_64-w64-mingw32-gcc
command -v "$mingw" >/dev/null || die "$mingw not found (Debian package gcc-mingw-w64-x86-64)"
[ -f "$fmu" ] || die "$fmu not found: run packaging/build_fmu.py first"
[ -f "$fmu3" ] || die "$fmu3 not found: run packaging/build_fmu.py first"

# The work folder lives under target/, where cargo already runs programs: a /tmp mounted noexec
# or small on some machine cannot stop wine there.
mkdir -p target
work=$(mktemp -d "$root/target/hv-wine.XXXXXX")
export WINEPREFIX="$work/prefix" WINEDEBUG=-all
# No Mono or Gecko installer prompts while the prefix is created (no .NET or HTML here).
export WINEDLLOVERRIDES="mscoree,mshtml="
cleanup() {
  "$wineserver" -k 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
winpath() { echo "Z:${1//\//\\}"; } # a Unix path as wine's Z: drive sees it
t0=$SECONDS
stage() { echo "== wine: $* (t = $((SECONDS - t0)) s)"; }

stage "unpack the FMU, build the stub DLL and the C programs"
unpacked="$work/fmu dir" # a space, so that every URI below is percent-encoded
mkdir -p "$unpacked" "$work/stub" "$work/bin"
"$py" -m zipfile -e "$fmu" "$unpacked"
dll="$unpacked/binaries/win64/HypersonicVehicle.dll"
so="$unpacked/binaries/linux64/HypersonicVehicle.so"
[ -f "$dll" ] || die "the FMU has no binaries/win64/HypersonicVehicle.dll"
cflags=(-std=c11 -Wall -Wextra -Werror -pedantic -O2 -I include)
"$mingw" -shared -O2 -Wall -Wextra -Werror -o "$work/stub/bcryptprimitives.dll" \
  tests/wine/bcryptprimitives.c -ladvapi32
"$mingw" "${cflags[@]}" -I tests/wine tests/c/loader.c -o "$work/bin/loader.exe"
"$mingw" "${cflags[@]}" -I tests/wine tests/wine/scenario.c -o "$work/bin/scenario.exe"
"$mingw" "${cflags[@]}" -I tests/wine tests/c/fmi3_loader.c -o "$work/bin/fmi3_loader.exe"
cc "${cflags[@]}" tests/wine/scenario.c -ldl -lm -o "$work/bin/scenario"
export WINEPATH
WINEPATH=$(winpath "$work/stub")
# Make the prefix. wineboot's exit status is not what is tested here (the programs below are):
# a boot that fails but leaves a complete prefix (registry and system32) goes on with a warning;
# one that leaves none is retried in a fresh prefix (twice), and the last one's output, the disk
# and the user are printed before giving up, so that a failure says why.
boot_prefix() {
  local try rc
  for try in 1 2 3; do
    rc=0
    { "$wine" wineboot --init && "$wineserver" -w; } >"$work/wineboot.log" 2>&1 || rc=$?
    if [ "$rc" = 0 ]; then
      [ "$try" = 1 ] || echo "test_wine: wineboot succeeded at attempt $try"
      return 0
    fi
    if [ -f "$WINEPREFIX/system.reg" ] && [ -d "$WINEPREFIX/drive_c/windows/system32" ]; then
      echo "test_wine: WARNING: wineboot exited $rc but the prefix is complete; its last lines:" >&2
      tail -n 20 "$work/wineboot.log" >&2 || true
      "$wineserver" -w 2>/dev/null || true
      return 0
    fi
    echo "test_wine: wineboot attempt $try failed (exit $rc); its last lines:" >&2
    tail -n 20 "$work/wineboot.log" >&2 || true
    "$wineserver" -k 2>/dev/null || true
    rm -rf "$WINEPREFIX"
    sleep 2
  done
  df -h "$work" /tmp >&2 || true
  id >&2 || true
  return 1
}
boot_prefix || die "wineboot failed three times (output above)"

read -r guid < <("$py" -c 'import sys, xml.etree.ElementTree as E; print(E.parse(sys.argv[1]).getroot().get("guid"))' "$unpacked/modelDescription.xml")
read -r -a vrs < <("$py" tests/wine/compare_traces.py vrs "$unpacked/modelDescription.xml")
vr_altitude=$("$py" -c 'import sys, xml.etree.ElementTree as E; print(next(v.get("valueReference") for v in E.parse(sys.argv[1]).getroot().iter("ScalarVariable") if v.get("name") == "altitude"))' "$unpacked/modelDescription.xml")

stage "the C loader on the win64 DLL"
res_win=$(winpath "$unpacked/resources")
res_uri_path=${res_win//\\//}
res_uri_path=${res_uri_path// /%20} # Z:/.../target/hv-wine.X/fmu%20dir/resources
for uri in "file:///$res_uri_path" "file:/$res_uri_path" "file://localhost/$res_uri_path" "file:///$res_uri_path/"; do
  out=$("$wine" "$work/bin/loader.exe" "$(winpath "$dll")" "$uri" "$guid" "$vr_altitude" "${vrs[0]}" 2>&1) \
    || { echo "$out"; die "loader failed with $uri"; }
  grep -q "resolved 34 fmi2 functions" <<<"$out" || { echo "$out"; die "loader did not resolve 34 functions"; }
  grep -q "loader: OK" <<<"$out" || { echo "$out"; die "loader not OK with $uri"; }
  echo "loader OK with $uri: $(grep 'altitude after' <<<"$out" | tr -d '\r')"
done

stage "the short scenario: linux64 natively, win64 under wine"
stop=3
linux_uri="file://${unpacked// /%20}/resources"
"$work/bin/scenario" "$so" "$linux_uri" "$guid" "${vrs[@]:0:1}" "$stop" "${vrs[@]:1}" >"$work/linux.txt"
"$wine" "$work/bin/scenario.exe" "$(winpath "$dll")" "file:///$res_uri_path" "$guid" "${vrs[0]}" "$stop" "${vrs[@]:1}" \
  | tr -d '\r' >"$work/wine.txt"
"$py" tests/wine/compare_traces.py compare "$unpacked/modelDescription.xml" "$work/linux.txt" "$work/wine.txt"

stage "the Rust FMI API tests cross-compiled for $target, run by wine"
CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER="$wine" cargo test --release --target "$target" --test fmi_api --test fmi3_api

stage "the FMI 3.0 C loader on the win64 DLL of the FMI 3.0 FMU"
unpacked3="$work/fmu3 dir"
mkdir -p "$unpacked3"
"$py" -m zipfile -e "$fmu3" "$unpacked3"
dll3="$unpacked3/binaries/x86_64-windows/HypersonicVehicle.dll"
[ -f "$dll3" ] || die "the FMI 3.0 FMU has no binaries/x86_64-windows/HypersonicVehicle.dll"
out=$("$wine" "$work/bin/fmi3_loader.exe" "$(winpath "$dll3")" "$(winpath "$unpacked3/resources")\\" "$guid" "$vr_altitude" 2>&1) \
  || { echo "$out"; die "the FMI 3.0 loader failed"; }
grep -q "fmi3 loader: OK" <<<"$out" || { echo "$out"; die "the FMI 3.0 loader not OK"; }
echo "$(grep 'resolved' <<<"$out" | tr -d '\r'); $(grep 'altitude' <<<"$out" | tr -d '\r')"
stage "done"
