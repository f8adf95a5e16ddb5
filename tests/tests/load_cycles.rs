//! Loading and unloading an FMU leaves nothing behind: no definitely-lost bytes under valgrind over
//! 20 load/instantiate/free/unload cycles of each packaged FMU, and a resident set that stays flat
//! over 100 cycles (`src/bin/load_cycle.rs` does the cycles with dlopen/dlclose); and one full
//! landing under valgrind without a memory error.

use std::process::Command;

use conformance::*;

/// The packaged library of `id`, extracted into a folder of its own for `test`, and its GUID.
fn library(id: &str, test: &str) -> (std::path::PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("conformance-{test}-{id}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let so = dir.join(format!("{id}.so"));
    std::fs::write(
        &so,
        zip_entry(&fmu_path(id), &format!("binaries/linux64/{id}.so")),
    )
    .unwrap();
    let md = String::from_utf8(zip_entry(&fmu_path(id), "modelDescription.xml")).unwrap();
    let i = md.find("guid=\"").expect("a guid") + 6;
    let guid = md[i..i + md[i..].find('"').unwrap()].to_string();
    (so, guid)
}

fn harness() -> &'static str {
    env!("CARGO_BIN_EXE_load_cycle")
}

#[test]
fn no_definitely_lost_bytes_over_20_load_cycles_under_valgrind() {
    for (id, _) in fmu_list() {
        let (so, guid) = library(&id, "valgrind");
        let out = Command::new("valgrind")
            .args([
                "--leak-check=full",
                "--errors-for-leak-kinds=definite",
                "--error-exitcode=9",
            ])
            .arg(harness())
            .arg(&so)
            .arg(&guid)
            .arg("20")
            .output()
            .expect("valgrind must be installed: scripts/setup does it");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && err.contains("definitely lost: 0 bytes in 0 blocks")
                || out.status.success() && err.contains("All heap blocks were freed"),
            "{id}: valgrind ({}) finds lost memory over 20 load/unload cycles:\n{}",
            out.status,
            err.lines()
                .filter(|l| l.contains("lost"))
                .collect::<Vec<_>>()
                .join("\n")
        );
        std::fs::remove_dir_all(so.parent().unwrap()).ok();
    }
}

#[test]
fn resident_set_stays_flat_over_100_load_cycles() {
    for (id, _) in fmu_list() {
        let (so, guid) = library(&id, "rss");
        let out = Command::new(harness())
            .arg(&so)
            .arg(&guid)
            .arg("100")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let line = String::from_utf8_lossy(&out.stdout);
        let kb: Vec<u64> = line
            .split_whitespace()
            .skip(1)
            .map(|x| x.parse().unwrap())
            .collect();
        let growth = kb[1].saturating_sub(kb[0]);
        // Flat: under 2.5 kB a cycle (allocator fragmentation); a leaked table was 33-124 kB.
        assert!(
            growth < 256,
            "{id}: RSS grew {growth} kB over 100 load/unload cycles ({line})"
        );
        std::fs::remove_dir_all(so.parent().unwrap()).ok();
    }
}

/// One full default landing (43.4 s simulated, six instances) in our master under valgrind's
/// memcheck: no invalid read or write, no use of uninitialised memory, in the master or any FMU.
#[test]
fn a_full_landing_under_valgrind_has_no_memory_error() {
    let master = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("landing-master");
    assert!(master.is_file(), "{} is missing", master.display());
    let out = Command::new("valgrind")
        .args(["--error-exitcode=9", "--leak-check=no"])
        .arg(&master)
        .arg(root().join("fmus/Landing.ssp"))
        .args(["--stop-time", "60", "--stop-when", "ugv.landed"])
        .output()
        .expect("valgrind must be installed: scripts/setup does it");
    let err = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && err.contains("ERROR SUMMARY: 0 errors from 0 contexts"),
        "valgrind ({}): {}",
        out.status,
        err.lines().rev().take(20).collect::<Vec<_>>().join("\n")
    );
    assert!(stdout.contains("'ugv.landed' at t = 43.42 s"), "{stdout}");
}
