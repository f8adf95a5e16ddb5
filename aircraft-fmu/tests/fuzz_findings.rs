//! Inputs found by the libFuzzer target of the aircraft (`fuzz/`), replayed as regression tests.

#[test]
fn fuzz_findings_replay_without_a_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with("fuzz-")
        {
            let data = std::fs::read(&p).unwrap();
            fmi2_export::testing::fuzz_instance::<aircraft_fmu::Aircraft>(&data);
        }
    }
}
