//! The Aircraft FMU's serialized states and value access under libFuzzer
//! (`fmi2_export::testing::fuzz_instance`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    fmi2_export::testing::fuzz_instance::<aircraft_fmu::Aircraft>(data);
});
