//! SSP 1.0 files as plain data: `SystemStructure.ssd` (SystemStructureDescription) and `.ssv`
//! parameter sets (SystemStructureParameterValues). No FMU is touched here; checking names and
//! types against the FMUs' model descriptions is done by [`crate::system`].
//!
//! Supported: one `ssd:System` of `ssd:Component`s (FMUs), their `ssd:Connectors`, component-to-
//! component `ssd:Connection`s with an optional `ssc:LinearTransformation`, `ssd:ParameterBindings`
//! on components and on the system (inline `ssv:ParameterSet` or `source="x.ssv"`, optional
//! `prefix`), `ssd:DefaultExperiment`, the libcosim annotation `osp:FixedStepAlgorithm
//! baseStepSize` and this project's annotation of the system's recommended stepping order
//! ([`STEPPING_ORDER_ANNOTATION`]). Everything else that changes the meaning of a system (nested systems, signal
//! dictionaries, parameter mappings, other transformations, connections to system connectors) is
//! refused with an error that names it, rather than silently ignored.

use crate::error::{Error, Result};
use crate::value::{Value, VarType};
use crate::xml::{self, Element};

/// The libcosim annotation type of `osp:FixedStepAlgorithm` and `osp:StepSizeHint`.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// The annotation type of the recommended Gauss-Seidel stepping order of a system: an
/// `ssc:Annotation` of the `ssd:System` (after its `ssd:Connections`) holding one element
/// `SteppingOrder` of namespace [`STEPPING_ORDER_NS`] whose attribute `order` lists every instance
/// once, comma-separated, as `--order` does:
///
/// ```xml
/// <ssd:Annotations>
///   <ssc:Annotation type="org.uav-ugv-landing.stepping-order">
///     <ul:SteppingOrder xmlns:ul="urn:uav-ugv-landing:ssp" order="a,b,c"/>
///   </ssc:Annotation>
/// </ssd:Annotations>
/// ```
pub const STEPPING_ORDER_ANNOTATION: &str = "org.uav-ugv-landing.stepping-order";
/// The namespace of the `SteppingOrder` element (matched by local name, like every SSP element).
pub const STEPPING_ORDER_NS: &str = "urn:uav-ugv-landing:ssp";
/// The only component type the master runs.
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";
/// The only parameter binding type.
pub const SSV_TYPE: &str = "application/x-ssp-parameter-set";

/// A parsed `SystemStructure.ssd`.
#[derive(Debug, Clone, PartialEq)]
pub struct Ssd {
    /// `name` of the SystemStructureDescription.
    pub name: String,
    /// `name` of the (single) `ssd:System`.
    pub system_name: String,
    pub components: Vec<SsdComponent>,
    pub connections: Vec<SsdConnection>,
    /// `ssd:ParameterBindings` of the system itself: names are `instance.variable` (after `prefix`).
    pub system_bindings: Vec<SsdBinding>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// `osp:FixedStepAlgorithm baseStepSize` (libcosim annotation), s.
    pub base_step_size: Option<f64>,
    /// The recommended stepping order ([`STEPPING_ORDER_ANNOTATION`]), instance names as written.
    pub stepping_order: Option<SteppingOrder>,
}

/// The system's stepping-order annotation: the names as written (checked against the components by
/// [`crate::system`]) and the line of its `ssc:Annotation`.
#[derive(Debug, Clone, PartialEq)]
pub struct SteppingOrder {
    pub names: Vec<String>,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    pub connectors: Vec<SsdConnector>,
    pub bindings: Vec<SsdBinding>,
    /// `osp:StepSizeHint value` (libcosim multirate); the master runs every FMU at the base step.
    pub step_size_hint: Option<f64>,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnector {
    pub name: String,
    /// `input`, `output`, `inout`, `parameter` or `calculatedParameter`.
    pub kind: String,
    /// The type child (`ssc:Real` ...), if given. `Err(name)` for a type the master does not support
    /// (`Enumeration`, `Binary`); that is an error only if the connector is used.
    pub ty: Option<std::result::Result<VarType, String>>,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdBinding {
    /// `source` attribute (an `.ssv` file relative to the SSD), if any.
    pub source: Option<String>,
    /// `prefix` attribute: prepended to every parameter name of the set before it is matched.
    pub prefix: String,
    /// Inline `ssd:ParameterValues/ssv:ParameterSet`.
    pub inline: Option<ParameterSet>,
    pub line: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsdConnection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    /// `ssc:LinearTransformation` (factor, offset), if given.
    pub linear: Option<(f64, f64)>,
    pub line: usize,
}

/// An `ssv:ParameterSet`, inline or from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: Option<String>,
    pub parameters: Vec<SsvParameter>,
    /// Where it came from, for messages (`SystemStructure.ssd line 12`, `params.ssv`).
    pub origin: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SsvParameter {
    pub name: String,
    pub value: Value,
    pub line: usize,
}

fn unsupported(file: &str, el: &Element, what: &str) -> Error {
    Error::system(format!(
        "{file} line {}: <{}> is not supported by landing-master ({what})",
        el.line, el.name
    ))
}

/// Parse the text of a `SystemStructure.ssd`; `file` names it in errors.
pub fn parse_ssd(text: &str, file: &str) -> Result<Ssd> {
    let root = xml::parse(text, file)?;
    if root.local != "SystemStructureDescription" {
        return Err(Error::system(format!(
            "{file} line {}: the root element is <{}>, expected <ssd:SystemStructureDescription>",
            root.line, root.name
        )));
    }
    check_version(&root, file, "ssd:SystemStructureDescription")?;
    let name = root.attr("name").unwrap_or("").to_string();
    let system = root.child("System").ok_or_else(|| {
        Error::system(format!(
            "{file} line {}: <{}> has no <ssd:System>",
            root.line, root.name
        ))
    })?;
    let system_name = system.attr("name").unwrap_or("").to_string();

    let mut components = Vec::new();
    if let Some(elements) = system.child("Elements") {
        for el in &elements.children {
            match el.local.as_str() {
                "Component" => components.push(parse_component(el, file)?),
                "System" => return Err(unsupported(file, el, "nested systems")),
                "SignalDictionaryReference" => {
                    return Err(unsupported(file, el, "signal dictionaries"));
                }
                _ => {}
            }
        }
    }

    let mut connections = Vec::new();
    if let Some(conns) = system.child("Connections") {
        for c in conns.children_named("Connection") {
            connections.push(parse_connection(c, file)?);
        }
    }

    let mut system_bindings = Vec::new();
    if let Some(pbs) = system.child("ParameterBindings") {
        for pb in pbs.children_named("ParameterBinding") {
            system_bindings.push(parse_binding(pb, file)?);
        }
    }
    if system.child("SignalDictionaries").is_some() {
        let el = system.child("SignalDictionaries").unwrap_or(system);
        return Err(unsupported(file, el, "signal dictionaries"));
    }
    let stepping_order = parse_stepping_order(system, file)?;

    let (mut start_time, mut stop_time, mut base_step_size) = (None, None, None);
    if let Some(de) = root.child("DefaultExperiment") {
        start_time = de.f64_attr("startTime", file)?;
        stop_time = de.f64_attr("stopTime", file)?;
        for fixed in osp_annotations(de)
            .filter_map(|a| a.child("Algorithm"))
            .flat_map(|alg| alg.children_named("FixedStepAlgorithm"))
        {
            base_step_size = fixed.f64_attr("baseStepSize", file)?;
        }
    }
    Ok(Ssd {
        name,
        system_name,
        components,
        connections,
        system_bindings,
        start_time,
        stop_time,
        base_step_size,
        stepping_order,
    })
}

/// The system's [`STEPPING_ORDER_ANNOTATION`], if any: one per system, one `SteppingOrder` element
/// with a non-empty `order`.
fn parse_stepping_order(system: &Element, file: &str) -> Result<Option<SteppingOrder>> {
    let mut found: Option<SteppingOrder> = None;
    let annotations = system
        .children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attr("type") == Some(STEPPING_ORDER_ANNOTATION));
    for a in annotations {
        let what = format!(
            "{file} line {}: stepping-order annotation ({STEPPING_ORDER_ANNOTATION})",
            a.line
        );
        if let Some(first) = &found {
            return Err(Error::system(format!(
                "{what}: the system already has one (line {}); give one stepping order",
                first.line
            )));
        }
        let el = match a.children.as_slice() {
            [el] if el.local == "SteppingOrder" => el,
            _ => {
                return Err(Error::system(format!(
                    "{what}: expected one <SteppingOrder order=\"a,b,...\"/> element \
                     (namespace {STEPPING_ORDER_NS})"
                )));
            }
        };
        let order = el.attr("order").ok_or_else(|| {
            Error::system(format!("{what}: <{}> has no attribute 'order'", el.name))
        })?;
        let names: Vec<String> = order.split(',').map(|s| s.trim().to_string()).collect();
        if names.iter().any(String::is_empty) {
            return Err(Error::system(format!(
                "{what}: order=\"{order}\" has an empty instance name; list the instances \
                 separated by commas"
            )));
        }
        found = Some(SteppingOrder {
            names,
            line: a.line,
        });
    }
    Ok(found)
}

/// `ssd:Annotations/ssc:Annotation type="com.opensimulationplatform"` children of an element.
fn osp_annotations(el: &Element) -> impl Iterator<Item = &Element> {
    el.children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attr("type") == Some(OSP_ANNOTATION))
}

fn parse_component(el: &Element, file: &str) -> Result<SsdComponent> {
    let name = el.req_attr("name", file)?.to_string();
    let source = el.req_attr("source", file)?.to_string();
    if let Some(t) = el.attr("type")
        && t != FMU_TYPE
    {
        return Err(Error::system(format!(
            "{file} line {}: component '{name}' has type '{t}'; only FMUs ({FMU_TYPE}) are supported",
            el.line
        )));
    }
    let mut connectors = Vec::new();
    if let Some(cs) = el.child("Connectors") {
        for c in cs.children_named("Connector") {
            let ty = c.children.iter().find_map(|t| match t.local.as_str() {
                "Real" => Some(Ok(VarType::Real)),
                "Integer" => Some(Ok(VarType::Integer)),
                "Boolean" => Some(Ok(VarType::Boolean)),
                "String" => Some(Ok(VarType::String)),
                "Enumeration" | "Binary" => Some(Err(t.local.clone())),
                _ => None,
            });
            connectors.push(SsdConnector {
                name: c.req_attr("name", file)?.to_string(),
                kind: c.req_attr("kind", file)?.to_string(),
                ty,
                line: c.line,
            });
        }
    }
    let mut bindings = Vec::new();
    if let Some(pbs) = el.child("ParameterBindings") {
        for pb in pbs.children_named("ParameterBinding") {
            bindings.push(parse_binding(pb, file)?);
        }
    }
    let mut step_size_hint = None;
    for a in osp_annotations(el) {
        if let Some(h) = a.child("StepSizeHint") {
            step_size_hint = h.f64_attr("value", file)?;
        }
    }
    Ok(SsdComponent {
        name,
        source,
        connectors,
        bindings,
        step_size_hint,
        line: el.line,
    })
}

fn parse_binding(pb: &Element, file: &str) -> Result<SsdBinding> {
    if let Some(t) = pb.attr("type")
        && t != SSV_TYPE
    {
        return Err(Error::system(format!(
            "{file} line {}: parameter binding of type '{t}' is not supported (only {SSV_TYPE})",
            pb.line
        )));
    }
    if let Some(m) = pb.child("ParameterMapping") {
        return Err(unsupported(file, m, "parameter mappings (.ssm)"));
    }
    let source = pb.attr("source").map(str::to_string);
    let inline = match pb.child("ParameterValues") {
        None => None,
        Some(pv) => {
            let set = pv.child("ParameterSet").ok_or_else(|| {
                Error::system(format!(
                    "{file} line {}: <{}> has no <ssv:ParameterSet>",
                    pv.line, pv.name
                ))
            })?;
            Some(parameter_set_from(set, file, file)?)
        }
    };
    if source.is_some() && inline.is_some() {
        return Err(Error::system(format!(
            "{file} line {}: a parameter binding has both source= and inline ParameterValues",
            pb.line
        )));
    }
    Ok(SsdBinding {
        source,
        prefix: pb.attr("prefix").unwrap_or("").to_string(),
        inline,
        line: pb.line,
    })
}

fn parse_connection(c: &Element, file: &str) -> Result<SsdConnection> {
    let (se, ee) = (c.attr("startElement"), c.attr("endElement"));
    let (Some(se), Some(ee)) = (se, ee) else {
        return Err(Error::system(format!(
            "{file} line {}: connection {}.{} -> {}.{} involves a system-level connector; only \
             component-to-component connections are supported (libcosim refuses the others too)",
            c.line,
            se.unwrap_or("<system>"),
            c.attr("startConnector").unwrap_or("?"),
            ee.unwrap_or("<system>"),
            c.attr("endConnector").unwrap_or("?"),
        )));
    };
    let mut linear = None;
    for t in &c.children {
        match t.local.as_str() {
            "LinearTransformation" => {
                let factor = t.f64_attr("factor", file)?.unwrap_or(1.0);
                let offset = t.f64_attr("offset", file)?.unwrap_or(0.0);
                if !factor.is_finite() || !offset.is_finite() {
                    return Err(Error::system(format!(
                        "{file} line {}: LinearTransformation factor and offset must be finite",
                        t.line
                    )));
                }
                linear = Some((factor, offset));
            }
            "BooleanMappingTransformation"
            | "IntegerMappingTransformation"
            | "EnumerationMappingTransformation" => {
                return Err(unsupported(file, t, "only LinearTransformation is"));
            }
            _ => {}
        }
    }
    Ok(SsdConnection {
        start_element: se.to_string(),
        start_connector: c.req_attr("startConnector", file)?.to_string(),
        end_element: ee.to_string(),
        end_connector: c.req_attr("endConnector", file)?.to_string(),
        linear,
        line: c.line,
    })
}

/// Parse the text of an `.ssv` file (root `ssv:ParameterSet`).
pub fn parse_ssv(text: &str, file: &str) -> Result<ParameterSet> {
    let root = xml::parse(text, file)?;
    if root.local != "ParameterSet" {
        return Err(Error::system(format!(
            "{file} line {}: the root element is <{}>, expected <ssv:ParameterSet>",
            root.line, root.name
        )));
    }
    check_version(&root, file, "ssv:ParameterSet")?;
    parameter_set_from(&root, file, file)
}

/// The `version` attribute (required by the SSP schemas) must be an SSP 1.x version: "1.0", or a
/// maintenance release such as "1.0.1"; SSP 2.0 and anything else is refused with a clear message
/// (it used to be accepted silently).
fn check_version(root: &Element, file: &str, what: &str) -> Result<()> {
    match root.attr("version") {
        Some(v) if v == "1.0" || v.starts_with("1.0.") => Ok(()),
        Some(v) => Err(Error::system(format!(
            "{file} line {}: <{what}> version=\"{v}\" is not supported: landing-master reads SSP \
             1.0 (version=\"1.0\")",
            root.line
        ))),
        None => Err(Error::system(format!(
            "{file} line {}: <{what}> has no version attribute (SSP 1.0 requires version=\"1.0\")",
            root.line
        ))),
    }
}

fn parameter_set_from(set: &Element, file: &str, origin: &str) -> Result<ParameterSet> {
    let mut parameters = Vec::new();
    if let Some(ps) = set.child("Parameters") {
        for p in ps.children_named("Parameter") {
            let name = p.req_attr("name", file)?.to_string();
            let Some(v) = p.children.iter().find(|c| c.local != "Annotations") else {
                return Err(Error::system(format!(
                    "{file} line {}: parameter '{name}' has no value element",
                    p.line
                )));
            };
            let raw = v.req_attr("value", file)?;
            let what = format!("{file} line {}: parameter '{name}'", v.line);
            let value = match v.local.as_str() {
                "Real" => Value::parse(VarType::Real, raw, &what)?,
                "Integer" => Value::parse(VarType::Integer, raw, &what)?,
                "Boolean" => Value::parse(VarType::Boolean, raw, &what)?,
                "String" => Value::String(raw.to_string()),
                other => {
                    return Err(Error::system(format!(
                        "{file} line {}: parameter '{name}' has type {other}, which is not supported \
                         (Real, Integer, Boolean, String)",
                        v.line
                    )));
                }
            };
            parameters.push(SsvParameter {
                name,
                value,
                line: v.line,
            });
        }
    }
    Ok(ParameterSet {
        name: set.attr("name").map(str::to_string),
        parameters,
        origin: origin.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="Demo"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="Root">
    <ssd:Elements>
      <ssd:Component name="a" source="resources/Channel.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="out_x" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="e" kind="input"><ssc:Enumeration name="E"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="p">
                <ssv:Parameters>
                  <ssv:Parameter name="delay"><ssv:Real value="0.05" unit="s"/></ssv:Parameter>
                  <ssv:Parameter name="seed"><ssv:Integer value="7"/></ssv:Parameter>
                  <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding source="resources/a.ssv" prefix="p_"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="resources/Channel.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="out_x" endElement="b" endConnector="in_x">
        <ssc:LinearTransformation factor="2" offset="0.5"/>
      </ssd:Connection>
      <ssd:Connection startElement="b" startConnector="out_x" endElement="a" endConnector="in_x"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="1" stopTime="5">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.02"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

    #[test]
    fn parses_components_connections_bindings_and_experiment() {
        let s = parse_ssd(SSD, "SystemStructure.ssd").unwrap();
        assert_eq!(s.name, "Demo");
        assert_eq!(s.system_name, "Root");
        assert_eq!(s.components.len(), 2);
        let a = &s.components[0];
        assert_eq!(
            (a.name.as_str(), a.source.as_str()),
            ("a", "resources/Channel.fmu")
        );
        assert_eq!(a.connectors[0].ty, Some(Ok(VarType::Real)));
        assert_eq!(a.connectors[1].ty, Some(Err("Enumeration".to_string())));
        assert_eq!(a.bindings.len(), 2);
        let set = a.bindings[0].inline.as_ref().unwrap();
        assert_eq!(set.parameters.len(), 3);
        assert_eq!(set.parameters[0].value, Value::Real(0.05));
        assert_eq!(set.parameters[1].value, Value::Integer(7));
        assert_eq!(set.parameters[2].value, Value::Boolean(true));
        assert_eq!(a.bindings[1].source.as_deref(), Some("resources/a.ssv"));
        assert_eq!(a.bindings[1].prefix, "p_");
        assert_eq!(s.connections.len(), 2);
        assert_eq!(s.connections[0].linear, Some((2.0, 0.5)));
        assert_eq!(s.connections[1].linear, None);
        assert_eq!(s.connections[1].line, 35);
        assert_eq!(s.start_time, Some(1.0));
        assert_eq!(s.stop_time, Some(5.0));
        assert_eq!(s.base_step_size, Some(0.02));
    }

    #[test]
    fn parses_the_stepping_order_annotation() {
        assert_eq!(parse_ssd(SSD, "S.ssd").unwrap().stepping_order, None);
        let text = SSD.replace(
            "    </ssd:Connections>\n",
            "    </ssd:Connections>\n    <ssd:Annotations>\n      \
             <ssc:Annotation type=\"org.example.other\"><p:X xmlns:p=\"urn:x\"/></ssc:Annotation>\n      \
             <ssc:Annotation type=\"org.uav-ugv-landing.stepping-order\">\n        \
             <ul:SteppingOrder xmlns:ul=\"urn:uav-ugv-landing:ssp\" order=\" b , a\"/>\n      \
             </ssc:Annotation>\n    </ssd:Annotations>\n",
        );
        let s = parse_ssd(&text, "S.ssd").unwrap();
        assert_eq!(
            s.stepping_order,
            Some(SteppingOrder {
                names: vec!["b".into(), "a".into()],
                line: 39,
            })
        );
    }

    #[test]
    fn refuses_system_level_connections() {
        let text = SSD.replace(r#"startElement="b" "#, "");
        let e = parse_ssd(&text, "S.ssd").unwrap_err();
        assert!(e.message.contains("S.ssd line 35"), "{}", e.message);
        assert!(
            e.message.contains("system-level connector"),
            "{}",
            e.message
        );
    }

    #[test]
    fn refuses_nested_systems_and_other_types() {
        let text = SSD.replace(
            r#"<ssd:Component name="b" source="resources/Channel.fmu"/>"#,
            r#"<ssd:System name="sub"/>"#,
        );
        let e = parse_ssd(&text, "S.ssd").unwrap_err();
        assert!(e.message.contains("nested systems"), "{}", e.message);
        let text = SSD.replace(
            r#"<ssd:Component name="b" source="resources/Channel.fmu"/>"#,
            r#"<ssd:Component name="b" source="b.ssd" type="application/x-ssp-definition"/>"#,
        );
        let e = parse_ssd(&text, "S.ssd").unwrap_err();
        assert!(
            e.message.contains("component 'b' has type"),
            "{}",
            e.message
        );
    }

    #[test]
    fn wrong_root_and_missing_attributes_are_named() {
        let e = parse_ssd("<Foo/>", "S.ssd").unwrap_err();
        assert!(
            e.message
                .contains("expected <ssd:SystemStructureDescription>")
        );
        let text = SSD.replace(
            r#"<ssd:Component name="b" source="resources/Channel.fmu"/>"#,
            r#"<ssd:Component name="b"/>"#,
        );
        let e = parse_ssd(&text, "S.ssd").unwrap_err();
        assert_eq!(
            e.message,
            "S.ssd line 29: <ssd:Component> has no attribute 'source'"
        );
    }

    #[test]
    fn parses_ssv_files() {
        let text = r#"<?xml version="1.0"?>
<ssv:ParameterSet version="1.0" name="x" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="a.delay"><ssv:Real value="0.3"/></ssv:Parameter>
    <ssv:Parameter name="a.tag"><ssv:String value="hi"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#;
        let s = parse_ssv(text, "x.ssv").unwrap();
        assert_eq!(s.name.as_deref(), Some("x"));
        assert_eq!(s.parameters[0].name, "a.delay");
        assert_eq!(s.parameters[0].value, Value::Real(0.3));
        assert_eq!(s.parameters[1].value, Value::String("hi".into()));
        let e = parse_ssv(&text.replace("0.3", "fast"), "x.ssv").unwrap_err();
        assert!(
            e.message.contains("x.ssv line 4: parameter 'a.delay'"),
            "{}",
            e.message
        );
        let e = parse_ssv(
            &text.replace(
                r#"<ssv:String value="hi"/>"#,
                r#"<ssv:Enumeration value="1"/>"#,
            ),
            "x.ssv",
        )
        .unwrap_err();
        assert!(e.message.contains("type Enumeration"), "{}", e.message);
    }
}
