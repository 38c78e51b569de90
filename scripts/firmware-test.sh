#!/usr/bin/env bash
# The same core on a robot's microcontroller, proven in an emulator (README, "On a robot").
#
# Builds firmware/ in release for both boards, runs each binary headless in QEMU until it
# exits (semihosting), and checks:
#   - fig5 (the core's simulator in a 100 Hz loop): exit status 0, and the trajectory
#     fingerprint it prints equals the "firmware" entry of tests/fingerprints.json, which
#     the native tests and the wasm suite check in their turn;
#   - law (the control loop alone, with an allocator that refuses): exit status 0.
# Boards: lm3s6965evb (Cortex-M3, thumbv7m-none-eabi; the Rust Embedded Book's) and
# netduinoplus2 (STM32F405, Cortex-M4F, thumbv7em-none-eabihf).
#
# Installs what is missing: Debian's qemu-system-arm and binutils-arm-none-eabi (apt-get),
# the two Rust targets (rustup). Each QEMU run may take up to PATHMANIFOLD_QEMU_TIMEOUT
# seconds (default 300; one takes under a second here): the test waits for QEMU's exit and
# the limit only stops a hung emulator.
set -euo pipefail
cd "$(dirname "$0")/.."
TIMEOUT=${PATHMANIFOLD_QEMU_TIMEOUT:-300}
BOARDS=("lm3s6965evb thumbv7m-none-eabi" "netduinoplus2 thumbv7em-none-eabihf")
PACKAGES=(qemu-system-arm binutils-arm-none-eabi)

say() { printf '\033[1m== %s\033[0m\n' "$*"; }
fail() { printf '\033[1;31m== firmware test FAILED: %s\033[0m\n' "$*" >&2; exit 1; }

# Debian packages, installed with apt when missing. With PATHMANIFOLD_PROVE_INSTALL set (CI,
# as ./dev does), packages already installed are downloaded afresh to prove the install path.
ensure_packages() {
  local missing=() p sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  for p in "${PACKAGES[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  if [ ${#missing[@]} -gt 0 ]; then
    say "installing Debian packages: ${missing[*]} (apt-get)"
    $sudo apt-get update -qq || fail "apt-get update failed: it needs Debian's package servers"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null \
      || fail "apt-get install ${missing[*]} failed"
  elif [ -n "${PATHMANIFOLD_PROVE_INSTALL:-}" ]; then
    local dir; dir=$(mktemp -d)
    say "proving the install path of ${PACKAGES[*]}: installed here already, so downloading them afresh into $dir"
    $sudo apt-get update -qq || fail "apt-get update failed: it needs Debian's package servers"
    (cd "$dir" && apt-get download "${PACKAGES[@]}" >/dev/null) || fail "apt-get download ${PACKAGES[*]} failed"
    rm -rf "$dir"
  fi
  command -v qemu-system-arm >/dev/null || fail "qemu-system-arm is not on PATH after installing it"
}

ensure_targets() {
  local have board target; have=$(rustup target list --installed)
  for board in "${BOARDS[@]}"; do
    target=${board#* }
    grep -qx "$target" <<<"$have" && continue
    say "adding Rust target $target (rustup)"
    rustup target add "$target" || fail "could not add the Rust target $target: rustup needs to reach its download server"
  done
}

# The trajectory's bits come from core, glam and libm: the firmware must build the same
# versions of them as the desktop workspace (whose builds made tests/fingerprints.json).
check_same_numerics() {
  local crate root fw
  for crate in glam libm; do
    root=$(grep -A1 "^name = \"$crate\"$" Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p' | sort -u)
    fw=$(grep -A1 "^name = \"$crate\"$" firmware/Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p' | sort -u)
    [ "$root" = "$fw" ] \
      || fail "firmware/Cargo.lock has $crate ${fw:-none}, Cargo.lock has ${root:-none}: align them (cargo update -p $crate --precise ... in firmware/)"
  done
}

expected_fingerprint() {
  tr -d ' \n' <tests/fingerprints.json | grep -o '"firmware":\["[0-9a-f]\{16\}"\]' | grep -o '[0-9a-f]\{16\}' \
    || fail "tests/fingerprints.json has no \"firmware\" entry of one 16-hex-digit fingerprint"
}

# run BOARD TARGET BIN: runs the binary in QEMU, prints its output, leaves it in $out.
run() {
  local board=$1 target=$2 bin=$3 elf rc=0 start ms
  elf=firmware/target/$target/release/$bin
  start=$(date +%s%N)
  out=$(timeout "$TIMEOUT" qemu-system-arm -machine "$board" -nographic -monitor none \
    -semihosting-config enable=on,target=native -kernel "$elf" 2>&1 </dev/null) || rc=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  # (QEMU's lm3s6965evb model says "Timer with period zero" of a timer the firmware never starts.)
  printf '%s\n' "$out" | sed -e '/^Timer with period zero, disabling$/d' -e 's/^/   | /'
  [ "$rc" != 124 ] || fail "$bin on $board: QEMU did not exit within $TIMEOUT s (PATHMANIFOLD_QEMU_TIMEOUT)"
  [ "$rc" = 0 ] || fail "$bin on $board: exited with status $rc (see its output above)"
  printf '   %s on %s: exit status 0 after %d.%03d s\n' "$bin" "$board" $((ms / 1000)) $((ms % 1000))
}

ensure_packages
ensure_targets
check_same_numerics
expected=$(expected_fingerprint)
passed=0
for board in "${BOARDS[@]}"; do
  name=${board% *} target=${board#* }
  say "firmware for $name ($target): cargo build --release"
  (cd firmware && cargo build --release --locked --target "$target") || fail "building the firmware for $target failed"
  say "fig5 on QEMU $name: the core's simulator in a 100 Hz control loop"
  run "$name" "$target" fig5
  got=$(sed -n 's/^fingerprint: \([0-9a-f]\{16\}\)$/\1/p' <<<"$out")
  [ -n "$got" ] || fail "fig5 on $name printed no line 'fingerprint: <16 hex digits>'"
  [ "$got" = "$expected" ] \
    || fail "fig5 on $name computed fingerprint $got, but tests/fingerprints.json's \"firmware\" entry (native and wasm) is $expected: the microcontroller's trajectory differs from the desktop's"
  echo "   fingerprint $got equals tests/fingerprints.json's \"firmware\" entry"
  passed=$((passed + 1))
  say "law on QEMU $name: the control loop alone, no heap"
  run "$name" "$target" law
  grep -qx ok <<<"$out" || fail "law on $name did not print its final 'ok'"
  passed=$((passed + 1))
done
echo "firmware: $passed passed, 0 failed"
