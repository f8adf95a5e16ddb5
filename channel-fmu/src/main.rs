//! Packaging and description tool of the Channel FMU (`xml`, `guid`, `package`, `check`).
#![deny(unsafe_code)]

fn main() {
    fmi2_export::tool::main::<channel_fmu::Channel>(fmi2_export::package::Docs {
        readme: include_str!("../README.md"),
        licenses: fmi2_export::package::LICENSES,
    })
}
