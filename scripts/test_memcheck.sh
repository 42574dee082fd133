#!/usr/bin/env bash
# Memory checking (valgrind memcheck, Debian package valgrind; scripts/setup_venv.sh installs it):
# the C loaders (FMI 2.0 and FMI 3.0) over the release library, then the release fuzz test binary
# replaying a corpus (seeds 1-2, HV_FUZZ_CALLS calls each) and 1000 instantiate/free cycles, and
# the FMI 3.0 fuzzer (seed 1, HV_FUZZ3_CALLS calls). Fails on any memcheck
# error or on memory definitely lost. Expects `cargo test --release` binaries (scripts/test.sh
# builds them first); builds what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "valgrind is required (Debian package valgrind)" >&2; exit 1; }
out=target/memcheck
mkdir -p "$out"
vg=(valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
    --show-leak-kinds=definite)

cargo build --release --quiet
cc -std=c11 -Wall -Wextra -Werror -I include tests/c/loader.c -ldl -o "$out/loader"
guid=$(sed -n 's/.*guid="\([^"]*\)".*/\1/p' modelDescription.xml | head -1)
vr() { grep -o "name=\"$1\" valueReference=\"[0-9]*\"" modelDescription.xml | grep -o '[0-9]*"$' | tr -d '"'; }
echo "== memcheck: C loader"
"${vg[@]}" "$out/loader" "$PWD/target/release/libHypersonicVehicle.so" "file://$PWD/resources" \
  "$guid" "$(vr altitude)" "$(vr delta_elevator)" > "$out/loader.log"
grep -q "loader: OK" "$out/loader.log"
echo "== memcheck: FMI 3.0 C loader"
cc -std=c11 -Wall -Wextra -Werror tests/c/fmi3_loader.c -ldl -o "$out/fmi3_loader"
"${vg[@]}" "$out/fmi3_loader" "$PWD/target/release/libHypersonicVehicle.so" "$PWD/resources/" \
  "$guid" "$(vr altitude)" > "$out/fmi3_loader.log"
grep -q "fmi3 loader: OK" "$out/fmi3_loader.log"

fuzz=$(cargo test --release --test fuzz_calls --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*fuzz_calls[^"]*\)".*/\1/p' | tail -1)
echo "== memcheck: fuzz corpus replay (seeds 1,2; ${HV_FUZZ_CALLS:=10000} calls each) and 1000 instantiate/free cycles"
HV_FUZZ_SEEDS=1,2 HV_FUZZ_CALLS=$HV_FUZZ_CALLS "${vg[@]}" "$fuzz" --test-threads=1 -q \
  ref_fmi2_fuzzed_call_sequences_keep_the_invariants ref_fmi2_instantiate_free_cycles
fuzz3=$(cargo test --release --test fuzz_fmi3 --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*fuzz_fmi3[^"]*\)".*/\1/p' | tail -1)
echo "== memcheck: FMI 3.0 fuzzer (seed 1; ${HV_FUZZ3_CALLS:=10000} calls)"
HV_FUZZ_SEEDS=1 HV_FUZZ_CALLS=$HV_FUZZ3_CALLS "${vg[@]}" "$fuzz3" --test-threads=1 -q \
  ref_fmi3_fuzzed_call_sequences_keep_the_invariants
echo "memcheck: 0 errors, nothing definitely lost"
