//! Packaging and description tool of the Ugv FMU (`xml`, `guid`, `package`, `check`).
#![deny(unsafe_code)]

fn main() {
    fmi2_export::tool::main::<ugv_fmu::Ugv>(fmi2_export::package::Docs {
        readme: include_str!("../README.md"),
        licenses: fmi2_export::package::LICENSES,
    })
}
