//! Picks the board's memory map by target: `thumbv7m-none-eabi` runs on QEMU's
//! `lm3s6965evb` (Cortex-M3), `thumbv7em-none-eabihf` on its `netduinoplus2` (STM32F405,
//! Cortex-M4F). The map goes to `OUT_DIR/memory.x`, where cortex-m-rt's `link.x` finds it.

use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let board = match target.as_str() {
        "thumbv7m-none-eabi" => "lm3s6965evb",
        "thumbv7em-none-eabihf" => "netduinoplus2",
        // A host `cargo check` or an unknown target: nothing to link for.
        _ => return,
    };
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let map = format!("memory/{board}.x");
    fs::copy(&map, out.join("memory.x")).unwrap_or_else(|e| panic!("copying {map}: {e}"));
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rustc-link-arg-bins=--nmagic");
    println!("cargo:rustc-env=PATHMANIFOLD_BOARD={board}");
    println!("cargo:rerun-if-changed={map}");
    println!("cargo:rerun-if-changed=build.rs");
}
