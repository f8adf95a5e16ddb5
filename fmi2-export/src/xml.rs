//! Generation of `modelDescription.xml` from a model's variable table (with `quick-xml`), the checks a
//! table must pass, and the GUID: a hash of the description itself, so that it changes exactly when the
//! interface (or its documentation) changes.

use std::collections::BTreeSet;
use std::collections::HashSet;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

use crate::log_category::LogCategory;
use crate::model::{Causality, Initial, Kind, Model, Var, VarTable, Variability};

/// The placeholder hashed in place of the GUID.
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// Check a variable table against the FMI 2.0 rules that the schema and FMPy's validator enforce.
pub fn check_table<M>(t: &VarTable<M>) -> Result<(), String> {
    let mut names = HashSet::new();
    names.insert("time");
    for v in &t.vars {
        if !names.insert(v.name) {
            return Err(format!("variable name {} is declared twice", v.name));
        }
        if v.name.is_empty() || v.name.chars().any(|c| c.is_control()) {
            return Err(format!(
                "variable name {:?} is empty or has control characters",
                v.name
            ));
        }
        if v.description.trim().is_empty() {
            return Err(format!("variable {} has no description", v.name));
        }
        legal(v)?;
        for d in v.dependencies {
            let ok = t
                .vars
                .iter()
                .any(|w| w.name == *d && w.causality == Causality::Input);
            if !ok {
                return Err(format!(
                    "output {} depends on {d}, which is not an input",
                    v.name
                ));
            }
            if v.dependencies.iter().filter(|e| *e == d).count() > 1 {
                return Err(format!("output {} lists the dependency {d} twice", v.name));
            }
        }
        if let Kind::Real {
            unit,
            display_unit,
            start,
            min,
            max,
            positive,
            ..
        } = &v.kind
        {
            if unit.is_empty() {
                return Err(format!("Real variable {} has no unit", v.name));
            }
            if !display_unit.is_empty() && !display_units(unit).iter().any(|d| d.0 == *display_unit)
            {
                return Err(format!(
                    "display unit {display_unit} of {} is not one unit {unit} defines",
                    v.name
                ));
            }
            if base_unit(unit).is_none() {
                return Err(format!(
                    "Real variable {} has unit {unit:?}, which has no SI base-unit definition \
                     (add it to base_unit in fmi2-export/src/xml.rs, one spelling per unit)",
                    v.name
                ));
            }
            for (what, x) in [("start", start), ("min", min), ("max", max)] {
                if let Some(x) = x
                    && !x.is_finite()
                {
                    return Err(format!("{what} of {} is not finite", v.name));
                }
            }
            if let (Some(lo), Some(hi)) = (min, max) {
                if lo > hi {
                    return Err(format!("range of {} is inverted", v.name));
                }
                if let Some(s) = start
                    && (s < lo || s > hi)
                {
                    return Err(format!("start {s} of {} is outside [{lo}, {hi}]", v.name));
                }
            }
            if *positive {
                // The rule is checked when a parameter is set (`Var::positive`); the start is finite here.
                if v.causality != Causality::Parameter {
                    return Err(format!(
                        "{} is declared positive but is not a parameter",
                        v.name
                    ));
                }
                if let Some(s) = start
                    && *s <= 0.0
                {
                    return Err(format!(
                        "start {s} of {} is not > 0 (declared positive)",
                        v.name
                    ));
                }
                if let Some(hi) = max
                    && *hi <= 0.0
                {
                    return Err(format!(
                        "range of {} (max {hi}) admits no positive value",
                        v.name
                    ));
                }
            }
        }
        let needs_start = v.causality == Causality::Input
            || matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx));
        if needs_start && !v.has_start() {
            return Err(format!("{} needs a start value", v.name));
        }
        if v.initial == Some(Initial::Calculated) && v.has_start() {
            return Err(format!(
                "{} is calculated and must not have a start value",
                v.name
            ));
        }
    }
    Ok(())
}

/// The legal (causality, variability, initial) combinations of FMI 2.0, section 2.2.7.
fn legal<M>(v: &Var<M>) -> Result<(), String> {
    use Causality as C;
    use Variability as V;
    let ok_cv = match (v.causality, v.variability) {
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable) => true,
        (C::Input, V::Discrete | V::Continuous) => true,
        (C::Output, V::Constant | V::Discrete | V::Continuous) => true,
        (C::Local, _) => true,
        (C::Independent, V::Continuous) => false, // only `time`, emitted by the layer
        _ => false,
    };
    if !ok_cv {
        return Err(format!(
            "{}: causality {} with variability {} is not allowed",
            v.name,
            v.causality.as_str(),
            v.variability.as_str()
        ));
    }
    if v.variability == V::Continuous && !matches!(v.kind, Kind::Real { .. }) {
        return Err(format!("{}: only Real variables can be continuous", v.name));
    }
    let ok_initial = matches!(
        (v.causality, v.initial),
        (C::Parameter, Some(Initial::Exact))
            | (
                C::CalculatedParameter,
                Some(Initial::Approx | Initial::Calculated)
            )
            | (C::Input, None)
            | (C::Output | C::Local, Some(_))
    );
    if !ok_initial {
        return Err(format!(
            "{}: initial {:?} is not allowed for its causality",
            v.name, v.initial
        ));
    }
    Ok(())
}

/// Shortest text that reads back as the same `f64` (Rust's `Display` for floats).
fn num(x: f64) -> String {
    format!("{x}")
}

/// Base units (SI exponents) of the unit names used by this project's models: one name per unit
/// (`N.s/m`, not also `N/(m/s)` or `kg/s`), so that a unit is spelled the same in every model
/// description and a connection's two ends can be compared by name too.
fn base_unit(name: &str) -> Option<Vec<(&'static str, i32)>> {
    let u = match name {
        "1" => vec![],
        "rad" => vec![("rad", 1)],
        "s" => vec![("s", 1)],
        "m" => vec![("m", 1)],
        "kg" => vec![("kg", 1)],
        "m/s" => vec![("m", 1), ("s", -1)],
        "m/s2" => vec![("m", 1), ("s", -2)],
        "rad/s" => vec![("rad", 1), ("s", -1)],
        "rad/s2" => vec![("rad", 1), ("s", -2)],
        "1/s" => vec![("s", -1)],
        "1/s2" => vec![("s", -2)],
        "N" => vec![("kg", 1), ("m", 1), ("s", -2)],
        "N.s/m" => vec![("kg", 1), ("s", -1)],
        "N/m" => vec![("kg", 1), ("s", -2)],
        "N/rad" => vec![("kg", 1), ("m", 1), ("s", -2), ("rad", -1)],
        "J" => vec![("kg", 1), ("m", 2), ("s", -2)],
        "J/kg" => vec![("m", 2), ("s", -2)],
        "W" => vec![("kg", 1), ("m", 2), ("s", -3)],
        "m2" => vec![("m", 2)],
        "kg.m2" => vec![("kg", 1), ("m", 2)],
        "kg/m3" => vec![("kg", 1), ("m", -3)],
        "m2/s3" => vec![("m", 2), ("s", -3)],
        "V" => vec![("kg", 1), ("m", 2), ("s", -3), ("A", -1)],
        "A" => vec![("A", 1)],
        "Ohm" => vec![("kg", 1), ("m", 2), ("s", -3), ("A", -2)],
        "s/m" => vec![("m", -1), ("s", 1)],
        "s2/m2" => vec![("m", -2), ("s", 2)],
        "1/N2" => vec![("kg", -2), ("m", -2), ("s", 4)],
        "(m/s)/N" => vec![("kg", -1), ("s", 1)],
        _ => return None,
    };
    Some(u)
}

/// The `copyright` attribute of every model description.
const COPYRIGHT: &str = "Copyright (c) 2026 The uav-ugv-landing developers";

/// The release date of each version, the model descriptions' `generationDateAndTime`: fixed per
/// version, so that a checked-in description (and its GUID, a hash of it) changes with the version
/// and the interface, not with every build. A new version adds its line here; a test fails until it
/// does.
const RELEASES: &[(&str, &str)] = &[("0.1.0", "2026-12-18T00:00:00Z")];

/// `generationDateAndTime` of `version` ([`RELEASES`]); a version without a line gets the epoch,
/// which the release test refuses.
fn release_date(version: &str) -> &'static str {
    RELEASES
        .iter()
        .find(|r| r.0 == version)
        .map_or("1970-01-01T00:00:00Z", |r| r.1)
}

/// The display units a unit defines, `(name, factor)` with `display = factor * value` (FMI 2.0
/// section 2.2.2, `DisplayUnit`); the first is the default of a variable of that unit.
pub(crate) fn display_units(unit: &str) -> &'static [(&'static str, f64)] {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    match unit {
        "rad" => &[("deg", DEG)],
        "rad/s" => &[("deg/s", DEG)],
        "rad/s2" => &[("deg/s2", DEG)],
        "m/s" => &[("km/h", 3.6)],
        _ => &[],
    }
}

/// The display unit written for a Real variable: the declared one, else the default of an angle's
/// unit (`deg`, `deg/s`, `deg/s2`); None: the unit itself.
fn display_unit_of(unit: &str, declared: &'static str) -> Option<&'static str> {
    if !declared.is_empty() {
        return Some(declared);
    }
    unit.starts_with("rad")
        .then(|| display_units(unit).first().map(|d| d.0))
        .flatten()
}

/// A 128-bit FNV-1a style hash formatted as a GUID.
fn guid_of(text: &str) -> String {
    let mut h1: u64 = 0xcbf2_9ce4_8422_2325;
    let mut h2: u64 = 0x6c62_272e_07bb_0142;
    for &b in text.as_bytes() {
        h1 ^= b as u64;
        h1 = h1.wrapping_mul(0x0000_0100_0000_01B3);
        h2 = h2.rotate_left(5) ^ (b as u64);
        h2 = h2.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    let a = h1.to_be_bytes();
    let b = h2.to_be_bytes();
    let mut g = [0u8; 16];
    g[..8].copy_from_slice(&a);
    g[8..].copy_from_slice(&b);
    // Mark it as a version-8 (custom) RFC 9562 UUID.
    g[6] = (g[6] & 0x0f) | 0x80;
    g[8] = (g[8] & 0x3f) | 0x80;
    format!(
        "{{{:02x}{:02x}{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}{:02x}{:02x}{:02x}{:02x}}}",
        g[0],
        g[1],
        g[2],
        g[3],
        g[4],
        g[5],
        g[6],
        g[7],
        g[8],
        g[9],
        g[10],
        g[11],
        g[12],
        g[13],
        g[14],
        g[15]
    )
}

struct Xml {
    w: Writer<Vec<u8>>,
}

impl Xml {
    fn open(&mut self, name: &str, attrs: &[(&str, String)], empty: bool) {
        let mut e = BytesStart::new(name);
        for (k, v) in attrs {
            e.push_attribute((*k, v.as_str()));
        }
        let ev = if empty {
            Event::Empty(e)
        } else {
            Event::Start(e)
        };
        self.w
            .write_event(ev)
            .expect("writing to a Vec cannot fail");
    }
    fn close(&mut self, name: &str) {
        self.w
            .write_event(Event::End(BytesEnd::new(name)))
            .expect("writing to a Vec cannot fail");
    }
}

/// The modelDescription.xml text and its GUID.
pub fn model_description<M: Model>(t: &VarTable<M>) -> (String, String) {
    let text = render::<M>(t, GUID_PLACEHOLDER);
    let guid = guid_of(&text);
    (text.replace(GUID_PLACEHOLDER, &guid), guid)
}

fn render<M: Model>(t: &VarTable<M>, guid: &str) -> String {
    let info = M::INFO;
    let mut x = Xml {
        w: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    x.w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("vec");
    x.open(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.name.into()),
            ("guid", guid.into()),
            ("description", info.description.into()),
            ("author", env!("CARGO_PKG_AUTHORS").into()),
            ("version", env!("CARGO_PKG_VERSION").into()),
            ("copyright", COPYRIGHT.into()),
            (
                "license",
                concat!(
                    env!("CARGO_PKG_LICENSE"),
                    " (texts in documentation/LICENSE-MIT.txt, documentation/LICENSE-APACHE.txt)"
                )
                .into(),
            ),
            ("generationTool", "fmi2-export (uav-ugv-landing)".into()),
            (
                "generationDateAndTime",
                release_date(env!("CARGO_PKG_VERSION")).into(),
            ),
            ("variableNamingConvention", "flat".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
        false,
    );
    x.open(
        "CoSimulation",
        &[
            ("modelIdentifier", info.name.into()),
            ("needsExecutionTool", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("canInterpolateInputs", "false".into()),
            ("maxOutputDerivativeOrder", "0".into()),
            ("canRunAsynchronuously", "false".into()),
            ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
            ("canNotUseMemoryManagementFunctions", "true".into()),
            ("canGetAndSetFMUstate", "true".into()),
            ("canSerializeFMUstate", "true".into()),
            ("providesDirectionalDerivative", "false".into()),
        ],
        true,
    );

    // Units actually used, sorted for a stable file.
    let mut units = BTreeSet::new();
    units.insert("s");
    for v in &t.vars {
        if let Kind::Real { unit, .. } = &v.kind {
            units.insert(*unit);
        }
    }
    x.open("UnitDefinitions", &[], false);
    for u in &units {
        match base_unit(u) {
            Some(base) => {
                x.open("Unit", &[("name", (*u).into())], false);
                let attrs: Vec<(&str, String)> =
                    base.iter().map(|(k, e)| (*k, e.to_string())).collect();
                x.open("BaseUnit", &attrs, true);
                for (name, factor) in display_units(u) {
                    let a = [("name", (*name).into()), ("factor", num(*factor))];
                    x.open("DisplayUnit", &a, true);
                }
                x.close("Unit");
            }
            None => x.open("Unit", &[("name", (*u).into())], true),
        }
    }
    x.close("UnitDefinitions");

    // Enumeration types of the mode selectors, in order of first use.
    let mut enums: Vec<&crate::model::Enumeration> = Vec::new();
    for v in &t.vars {
        if let Kind::Integer {
            enumeration: Some(e),
            ..
        } = &v.kind
            && !enums.iter().any(|d| d.name == e.name)
        {
            enums.push(e);
        }
    }
    if !enums.is_empty() {
        x.open("TypeDefinitions", &[], false);
        for e in enums {
            let a = [
                ("name", e.name.into()),
                ("description", e.description.into()),
            ];
            x.open("SimpleType", &a, false);
            x.open("Enumeration", &[], false);
            for (k, (name, desc)) in e.items.iter().enumerate() {
                let a = [
                    ("name", (*name).into()),
                    ("value", k.to_string()),
                    ("description", (*desc).into()),
                ];
                x.open("Item", &a, true);
            }
            x.close("Enumeration");
            x.close("SimpleType");
        }
        x.close("TypeDefinitions");
    }

    x.open("LogCategories", &[], false);
    for c in LogCategory::EVERY {
        let (name, desc) = (c.name(), c.description());
        x.open(
            "Category",
            &[("name", name.into()), ("description", desc.into())],
            true,
        );
    }
    x.close("LogCategories");

    x.open(
        "DefaultExperiment",
        &[
            ("startTime", num(info.start_time)),
            ("stopTime", num(info.stop_time)),
            ("stepSize", num(info.step_size)),
        ],
        true,
    );

    x.open("ModelVariables", &[], false);
    x.open(
        "ScalarVariable",
        &[
            ("name", "time".into()),
            ("valueReference", "0".into()),
            ("description", "Simulation time".into()),
            ("causality", "independent".into()),
            ("variability", "continuous".into()),
        ],
        false,
    );
    x.open("Real", &[("unit", "s".into())], true);
    x.close("ScalarVariable");
    for (i, v) in t.vars.iter().enumerate() {
        let mut attrs: Vec<(&str, String)> = vec![
            ("name", v.name.into()),
            ("valueReference", (i + 1).to_string()),
            ("description", v.description.into()),
            ("causality", v.causality.as_str().into()),
            ("variability", v.variability.as_str().into()),
        ];
        if let Some(init) = v.initial {
            attrs.push(("initial", init.as_str().into()));
        }
        x.open("ScalarVariable", &attrs, false);
        match &v.kind {
            Kind::Real {
                start,
                unit,
                display_unit,
                min,
                max,
                ..
            } => {
                let mut a: Vec<(&str, String)> = vec![("unit", (*unit).into())];
                if let Some(d) = display_unit_of(unit, display_unit) {
                    a.push(("displayUnit", d.into()));
                }
                if let Some(m) = min {
                    a.push(("min", num(*m)));
                }
                if let Some(m) = max {
                    a.push(("max", num(*m)));
                }
                if let Some(s) = start {
                    a.push(("start", num(*s)));
                }
                x.open("Real", &a, true);
            }
            Kind::Integer {
                start,
                min,
                max,
                enumeration,
                ..
            } => {
                let mut a: Vec<(&str, String)> = vec![];
                if let Some(e) = enumeration {
                    a.push(("declaredType", e.name.into()));
                }
                if let Some(m) = min {
                    a.push(("min", m.to_string()));
                }
                if let Some(m) = max {
                    a.push(("max", m.to_string()));
                }
                if let Some(s) = start {
                    a.push(("start", s.to_string()));
                }
                let element = if enumeration.is_some() {
                    "Enumeration"
                } else {
                    "Integer"
                };
                x.open(element, &a, true);
            }
            Kind::Boolean { start, .. } => {
                let a: Vec<(&str, String)> = start
                    .map(|s| vec![("start", s.to_string())])
                    .unwrap_or_default();
                x.open("Boolean", &a, true);
            }
            Kind::Str { start, .. } => {
                let a: Vec<(&str, String)> = start
                    .as_ref()
                    .map(|s| vec![("start", s.clone())])
                    .unwrap_or_default();
                x.open("String", &a, true);
            }
        }
        x.close("ScalarVariable");
    }
    x.close("ModelVariables");

    // ModelStructure (section 2.2.8): every output with the inputs it depends on directly
    // (`Var::depends_on`; `dependencies=""` for one that follows from the state alone), and as initial
    // unknowns the outputs that are calculated or approx plus all calculated parameters, their
    // attribute left out ("depends on all knowns", always true).
    let index = |i: usize| (i + 2).to_string(); // 1-based, `time` is index 1
    let index_of = |name: &str| {
        t.vars
            .iter()
            .position(|v| v.name == name)
            .expect("check_table: dependencies name inputs")
    };
    x.open("ModelStructure", &[], false);
    let outputs: Vec<usize> = (0..t.vars.len())
        .filter(|&i| t.vars[i].causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.open("Outputs", &[], false);
        for &i in &outputs {
            let mut deps: Vec<usize> = t.vars[i].dependencies.iter().map(|n| index_of(n)).collect();
            deps.sort_unstable();
            let list: Vec<String> = deps.iter().map(|&j| index(j)).collect();
            let kinds = vec!["dependent"; list.len()];
            x.open(
                "Unknown",
                &[
                    ("index", index(i)),
                    ("dependencies", list.join(" ")),
                    ("dependenciesKind", kinds.join(" ")),
                ],
                true,
            );
        }
        x.close("Outputs");
    }
    let initial_unknowns: Vec<usize> = (0..t.vars.len())
        .filter(|&i| {
            let v = &t.vars[i];
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    if !initial_unknowns.is_empty() {
        x.open("InitialUnknowns", &[], false);
        for &i in &initial_unknowns {
            x.open("Unknown", &[("index", index(i))], true);
        }
        x.close("InitialUnknowns");
    }
    x.close("ModelStructure");
    x.close("fmiModelDescription");
    let mut s = String::from_utf8(x.w.into_inner()).expect("the writer only writes UTF-8");
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_sensitive() {
        let a = guid_of("abc");
        assert_eq!(a, guid_of("abc"));
        assert_ne!(a, guid_of("abd"));
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }

    #[derive(Default)]
    struct Probe {
        y: f64,
    }

    fn table_with_unit(unit: &'static str) -> VarTable<Probe> {
        let mut t = VarTable::<Probe>::default();
        t.output("y", "A probe", |m: &Probe| m.y).unit(unit);
        t
    }

    #[test]
    fn a_unit_needs_its_one_base_unit_definition() {
        assert_eq!(check_table(&table_with_unit("N.s/m")), Ok(()));
        // Another spelling of N.s/m is refused: one name per unit.
        let e = check_table(&table_with_unit("N/(m/s)")).unwrap_err();
        assert!(
            e.contains("y has unit \"N/(m/s)\", which has no SI base-unit definition"),
            "{e}"
        );
        assert_eq!(base_unit("J/kg"), Some(vec![("m", 2), ("s", -2)]));
    }

    #[test]
    fn this_version_has_its_release_date() {
        let v = env!("CARGO_PKG_VERSION");
        assert!(
            RELEASES.iter().any(|r| r.0 == v),
            "version {v} has no line in RELEASES (fmi2-export/src/xml.rs): add its release date"
        );
        let d = release_date(v);
        // xs:dateTime in UTC, as FMI 2.0 section 2.2.1 asks for generationDateAndTime.
        assert_eq!(d.len(), 20);
        assert!(d.ends_with('Z') && d.as_bytes()[10] == b'T', "{d}");
    }

    #[test]
    fn angles_show_in_degrees_and_a_declared_display_unit_must_exist() {
        assert_eq!(display_unit_of("rad", ""), Some("deg"));
        assert_eq!(display_unit_of("rad/s", ""), Some("deg/s"));
        assert_eq!(display_unit_of("m/s", ""), None);
        assert_eq!(display_unit_of("m/s", "km/h"), Some("km/h"));
        let (name, f) = display_units("rad")[0];
        assert_eq!(name, "deg");
        assert!((f * std::f64::consts::PI - 180.0).abs() < 1e-12);
        assert!(display_units("m/s").iter().any(|d| d == &("km/h", 3.6)));
        assert!(display_units("N").is_empty());
    }

    #[test]
    fn numbers_round_trip() {
        for x in [0.1, 1e-9, 20.0, -0.069, 1.0 / 3.0, 6.02e23] {
            assert_eq!(num(x).parse::<f64>().unwrap(), x);
        }
    }
}
