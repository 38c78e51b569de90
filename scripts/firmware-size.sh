#!/usr/bin/env bash
# Footprint of the firmware (README, "On a robot"): flash and RAM of both binaries on both
# boards, from the linked ELF files (arm-none-eabi-size, from binutils-arm-none-eabi).
#
#   fig5  the Fig. 5 run: ControlLoop + the core's Simulation (Scene, RK4, recording, fingerprint)
#   law   the control loop alone (ControlLoop: KimMinor, PolarError::track), no Simulation, no heap
#
# flash = .vector_table + .text + .rodata (+ .data's initial values, 0 here): what the chip's
# flash holds. RAM = .data + .bss + .uninit: the statics, the heap's buffer among them (its
# size from the symbol HEAP_MEMORY). With QEMU installed the binaries are also run, and the
# heap and stack peaks they measure are added (a stack has no size until it runs: the
# firmware paints it at reset and reports how much of the paint was overwritten).
# Then, for the Cortex-M3 build, where the flash goes, by crate (symbol sizes, arm-none-eabi-nm).
set -euo pipefail
cd "$(dirname "$0")/.."
BOARDS=("lm3s6965evb thumbv7m-none-eabi" "netduinoplus2 thumbv7em-none-eabihf")

if ! command -v arm-none-eabi-size >/dev/null; then
  sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
  echo "== installing binutils-arm-none-eabi (apt-get)" >&2
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq binutils-arm-none-eabi >/dev/null \
    || { echo "apt-get install binutils-arm-none-eabi failed" >&2; exit 1; }
fi

kib() { awk -v b="$1" 'BEGIN { if (b < 1024) printf "%d B", b; else printf "%.1f KiB", b / 1024 }'; }
# section ELF NAME: the size of one section (0 if absent).
section() { arm-none-eabi-size -A "$1" | awk -v s="$2" '$1 == s { print $2; found = 1 } END { if (!found) print 0 }'; }

echo "| build | board (target) | flash | RAM (static) | of which heap | heap peak | stack peak |"
echo "|---|---|---|---|---|---|---|"
for board in "${BOARDS[@]}"; do
  name=${board% *} target=${board#* }
  rustup target list --installed | grep -qx "$target" || rustup target add "$target" >&2
  (cd firmware && cargo build --release --locked --target "$target" --quiet) >&2
  for bin in fig5 law; do
    elf=firmware/target/$target/release/$bin
    flash=$(($(section "$elf" .vector_table) + $(section "$elf" .text) + $(section "$elf" .rodata) + $(section "$elf" .data)))
    ram=$(($(section "$elf" .data) + $(section "$elf" .bss) + $(section "$elf" .uninit)))
    heap=$(arm-none-eabi-nm -S -t d -C "$elf" | awk '/HEAP_MEMORY/ { print $2 + 0; found = 1 } END { if (!found) print 0 }')
    heap_peak="—" stack_peak="—"
    if command -v qemu-system-arm >/dev/null; then
      out=$(timeout 300 qemu-system-arm -machine "$name" -nographic -monitor none \
        -semihosting-config enable=on,target=native -kernel "$elf" 2>/dev/null </dev/null) || true
      heap_peak=$(sed -n 's/.*heap peak \([0-9]*\) of.*/\1/p' <<<"$out")
      heap_peak=${heap_peak:+$(kib "$heap_peak")}
      heap_peak=${heap_peak:-none}
      stack_peak=$(sed -n 's/.*stack peak \([0-9]*\) of.*/\1/p' <<<"$out")
      stack_peak=${stack_peak:+$(kib "$stack_peak")}
    fi
    [ "$heap" = 0 ] && heap_text="none" || heap_text=$(kib "$heap")
    echo "| $bin | $name ($target) | $(kib "$flash") | $(kib "$ram") | $heap_text | $heap_peak | ${stack_peak:-?} |"
  done
done

echo
echo "Flash by crate, thumbv7m-none-eabi (sizes of the symbols in .text and .rodata; the loop and"
echo "what is inlined into it count as the binary's own):"
echo
echo "| crate | fig5 | law |"
echo "|---|---|---|"
by_crate() {
  arm-none-eabi-nm -S -t d -C "firmware/target/thumbv7m-none-eabi/release/$1" | awk '
    $3 ~ /^[tTrR]$/ && NF >= 4 {
      name = $4; for (i = 5; i <= NF; i++) name = name " " $i
      sub(/^[<&]+/, "", name); sub(/^(mut |dyn )/, "", name)
      crate = name; sub(/[^A-Za-z0-9_].*/, "", crate)
      if (crate ~ /^(pathmanifold|glam)$/) g = "pathmanifold, glam (the law, the simulator)"
      else if (crate == "libm") g = "libm (atan2, sin, cos, tanh, ...)"
      else if (crate ~ /^(compiler_builtins|__aeabi_|__udiv|__div|__mul|__add|mem|fmin|fmax)/) g = "compiler_builtins (soft-float f64, memcpy)"
      else if (crate ~ /^(core|alloc|__rustc|f64|u64|u32|i64|i32|usize|str|T)$/) g = "core, alloc (formatting the report, panics, Vec)"
      else if (crate ~ /^(cortex_m|cortex_m_rt|cortex_m_semihosting|panic_semihosting|embedded_alloc|linked_list_allocator|critical_section|Reset|__INTERRUPTS|__EXCEPTIONS|__RESET_VECTOR|DefaultHandler|DefaultPreInit|HardFault|_critical_section)/) g = "cortex-m-rt, semihosting, heap, vectors"
      else if (crate ~ /^(fig5|law|pathmanifold_firmware|main)$/) g = "the binary (main, the loop inlined)"
      else if (crate == "") g = "unnamed constants (strings, tables)"
      else g = "other"
      size[g] += $2 + 0
    }
    END { for (g in size) printf "%s\t%d\n", g, size[g] }'
}
join -t $'\t' -a 1 -a 2 -e 0 -o 0,1.2,2.2 <(by_crate fig5 | sort) <(by_crate law | sort) \
  | sort -t $'\t' -k2,2nr | while IFS=$'\t' read -r group fig5 law; do
    echo "| $group | $(kib "$fig5") | $(kib "$law") |"
  done
