//! Every refused input gets a clear error that names the thing (file and line, instance,
//! variable, FMI function, simulation time), and an FMU failure keeps the rows recorded so far.

mod common;

use common::*;
use landing_master::{Error, ErrorKind, Options, Simulation, System};

/// series.ssd with `from` replaced by `to` (the replacement must hit).
fn series_with(from: &str, to: &str) -> String {
    let text = data("series.ssd");
    assert!(text.contains(from), "{from}");
    text.replacen(from, to, 1)
}

fn load_err(name: &str, ssd: &str) -> Error {
    let d = folder_system(name, ssd, &[]);
    let e = System::load(&d).expect_err("the system must be refused");
    eprintln!("{name}: {e}");
    e
}

fn sim_err(name: &str, opts: Options) -> Error {
    let sys = load_folder(name, "series.ssd");
    let e = match Simulation::new(&sys, opts) {
        Err(e) => e,
        Ok(mut sim) => sim.run().expect_err("the run must fail"),
    };
    eprintln!("{name}: {e}");
    e
}

/// "line N" of the first line of `text` that contains `needle`.
fn line_of(text: &str, needle: &str) -> String {
    let n = text.lines().position(|l| l.contains(needle)).expect(needle) + 1;
    format!("line {n}")
}

fn has(e: &Error, parts: &[&str]) {
    for p in parts {
        assert!(e.message.contains(p), "'{p}' not in: {}", e.message);
    }
}

const CONN_AB: &str = r#"<ssd:Connection startElement="a" startConnector="out_x" endElement="b" endConnector="in_x"/>"#;

#[test]
fn missing_fmu_file() {
    let text = series_with(
        r#"<ssd:Component name="b" source="resources/Channel.fmu""#,
        r#"<ssd:Component name="b" source="resources/Missing.fmu""#,
    );
    let e = load_err("missing_fmu", &text);
    assert_eq!(e.kind, ErrorKind::System);
    has(
        &e,
        &[
            &line_of(&text, "Missing.fmu"),
            "component 'b'",
            "resources/Missing.fmu",
            "not found",
        ],
    );
    // Inside a zip: the entry is named.
    let p = ssp_system(
        "missing_fmu_zip",
        Some(&series_with(
            r#"source="resources/Channel.fmu" type="application/x-fmu-sharedlibrary">"#,
            r#"source="Channel.fmu">"#,
        )),
        &[],
    );
    let e = System::load(&p).unwrap_err();
    has(
        &e,
        &["component 'c'", "no entry 'Channel.fmu' in the archive"],
    );
}

#[test]
fn a_file_that_is_not_an_fmu() {
    let d = folder_system(
        "not_an_fmu",
        &data("series.ssd"),
        &[("resources/Channel.fmu", "hello")],
    );
    let e = System::load(&d).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Fmu);
    has(
        &e,
        &["component 'c'", "cannot import the FMU", "Channel.fmu"],
    );
}

#[test]
fn unknown_instance_or_variable_in_a_connection() {
    let e = load_err(
        "unknown_instance_conn",
        &series_with(
            CONN_AB,
            &CONN_AB.replace(r#"startElement="a""#, r#"startElement="aa""#),
        ),
    );
    has(
        &e,
        &[
            &line_of(&data("series.ssd"), CONN_AB),
            "connection aa.out_x -> b.in_x",
            "unknown instance 'aa'",
            "did you mean 'a'",
            "instances: c, b, a",
        ],
    );
    let e = load_err(
        "unknown_variable_conn",
        &series_with(CONN_AB, &CONN_AB.replace(r#""out_x""#, r#""out_q""#)),
    );
    has(&e, &["instance 'a' (Channel) has no variable 'out_q'"]);
}

#[test]
fn type_mismatch_in_a_connection() {
    let e = load_err(
        "type_mismatch_conn",
        &series_with(CONN_AB, &CONN_AB.replace(r#""out_x""#, r#""valid""#)),
    );
    has(
        &e,
        &["type mismatch: Boolean output a.valid to Real input b.in_x"],
    );
    // A connector declared with another type than the FMU's.
    let e = load_err(
        "type_mismatch_connector",
        &series_with(
            r#"<ssd:Connector name="in_x" kind="input"><ssc:Real/></ssd:Connector>"#,
            r#"<ssd:Connector name="in_x" kind="input"><ssc:Integer/></ssd:Connector>"#,
        ),
    );
    has(
        &e,
        &[
            &line_of(&data("series.ssd"), r#"<ssd:Connector name="in_x""#),
            "connector c.in_x is declared Integer, but the FMU variable is Real",
        ],
    );
    // A transformation on a non-Real connection.
    let e = load_err(
        "transform_integer",
        &series_with(
            CONN_AB,
            r#"<ssd:Connection startElement="a" startConnector="n_sent" endElement="b" endConnector="in_x"><ssc:LinearTransformation factor="2"/></ssd:Connection>"#,
        ),
    );
    has(
        &e,
        &["type mismatch: Integer output a.n_sent to Real input b.in_x"],
    );
}

#[test]
fn an_input_driven_twice() {
    let second = r#"<ssd:Connection startElement="c" startConnector="out_x" endElement="b" endConnector="in_x"/>"#;
    let text = series_with(CONN_AB, &format!("{CONN_AB}\n      {second}"));
    let e = load_err("driven_twice", &text);
    has(
        &e,
        &[
            &format!("{}: connection c.out_x -> b.in_x", line_of(&text, second)),
            "the input b.in_x is already driven by a.out_x",
            &format!("{})", line_of(&text, CONN_AB)),
        ],
    );
}

#[test]
fn connections_from_an_input_or_to_an_output() {
    let e = load_err(
        "from_input",
        &series_with(
            CONN_AB,
            &CONN_AB.replace(r#"startConnector="out_x""#, r#"startConnector="in_y""#),
        ),
    );
    has(
        &e,
        &[
            "connection a.in_y -> b.in_x",
            "the start a.in_y is an input",
            "from an output to an input",
        ],
    );
    let e = load_err(
        "to_output",
        &series_with(
            CONN_AB,
            &CONN_AB.replace(r#"endConnector="in_x""#, r#"endConnector="out_y""#),
        ),
    );
    has(&e, &["the end b.out_y is an output"]);
    let e = load_err(
        "to_parameter",
        &series_with(
            CONN_AB,
            &CONN_AB.replace(r#"endConnector="in_x""#, r#"endConnector="delay""#),
        ),
    );
    has(&e, &["the end b.delay is a parameter (fixed)"]);
}

#[test]
fn broken_system_files_say_which_file_and_where() {
    // Malformed XML: an end tag that does not match.
    let e = load_err(
        "malformed",
        &series_with("</ssd:Connectors>", "</ssd:Connector>"),
    );
    assert_eq!(e.kind, ErrorKind::Syntax);
    has(&e, &["SystemStructure.ssd line 16", "malformed XML"]);
    // Truncated file.
    let text = data("series.ssd");
    let e = load_err("truncated", &text[..text.len() / 2]);
    has(
        &e,
        &["SystemStructure.ssd", "malformed XML", "is not closed"],
    );
    // No SystemStructure.ssd in a folder, or in an archive.
    let d = scratch("no_ssd_folder");
    let e = System::load(&d).unwrap_err();
    has(&e, &["has no SystemStructure.ssd"]);
    let p = ssp_system("no_ssd_zip", None, &[("readme.txt", "x")]);
    let e = System::load(&p).unwrap_err();
    has(
        &e,
        &[
            "system.ssp has no SystemStructure.ssd at the root",
            "resources/Channel.fmu",
        ],
    );
    // A path that does not exist, a file that is not a zip.
    let e = System::load(scratch("nothing").join("x.ssp")).unwrap_err();
    has(&e, &["x.ssp does not exist"]);
    let f = scratch("not_zip").join("x.ssp");
    std::fs::write(&f, "not a zip").unwrap();
    let e = System::load(&f).unwrap_err();
    has(&e, &["x.ssp is not a readable .ssp zip archive"]);
    // A missing .ssv source.
    let d = folder_system("missing_ssv", &data("params.ssd"), &[]);
    let e = System::load(&d).unwrap_err();
    has(
        &e,
        &[
            "the parameter set source=\"resources/b.ssv\"",
            "b.ssv not found",
        ],
    );
    // A broken .ssv.
    let d = folder_system(
        "broken_ssv",
        &data("params.ssd"),
        &[("resources/b.ssv", "<ssv:ParameterSet><ssv:Parameters>")],
    );
    let e = System::load(&d).unwrap_err();
    has(&e, &["b.ssv", "malformed XML"]);
    // A binding that names an unknown variable.
    let d = folder_system(
        "unknown_ssv_var",
        &data("params.ssd").replace(
            r#"name="delay"><ssv:Real value="0.05""#,
            r#"name="dealy"><ssv:Real value="0.05""#,
        ),
        &[("resources/b.ssv", &data("b.ssv"))],
    );
    let e = System::load(&d).unwrap_err();
    has(
        &e,
        &[
            "(parameter set of 'a')",
            "has no variable 'dealy'",
            "did you mean 'delay'",
        ],
    );
}

#[test]
fn bad_set_overrides() {
    let set = |s: &str| Options {
        sets: vec![s.to_string()],
        ..Options::default()
    };
    let e = sim_err("set_unknown_instance", set("zz.delay=1"));
    has(&e, &["--set 'zz.delay=1'", "unknown instance 'zz'"]);
    let e = sim_err("set_unknown_var", set("a.dleay=1"));
    has(
        &e,
        &[
            "--set 'a.dleay=1'",
            "has no variable 'dleay'",
            "did you mean 'delay'",
        ],
    );
    let e = sim_err("set_bad_real", set("a.delay=abc"));
    has(
        &e,
        &["type mismatch: a.delay is Real, and 'abc' is not a finite number"],
    );
    let e = sim_err("set_bad_int", set("a.seed=1.5"));
    has(
        &e,
        &["a.seed is Integer, and '1.5' is not a 32-bit integer"],
    );
    let e = sim_err("set_output", set("a.out_x=1"));
    has(&e, &["a.out_x is an output and cannot be set"]);
    let e = sim_err("set_driven", set("b.in_x=1"));
    has(&e, &["b.in_x is driven by the connection from a.out_x"]);
    let e = sim_err("set_no_equals", set("a.delay"));
    assert_eq!(e.kind, ErrorKind::Usage);
    has(&e, &["expected instance.variable=value"]);
}

#[test]
fn bad_record_and_stop_conditions() {
    let e = sim_err(
        "record_unknown",
        Options {
            record: vec!["a.zz".into()],
            ..Options::default()
        },
    );
    has(&e, &["--record 'a.zz'", "no variable 'zz'"]);
    let e = sim_err(
        "record_unknown_instance",
        Options {
            record: vec!["q.*".into()],
            ..Options::default()
        },
    );
    has(&e, &["--record 'q.*'", "unknown instance 'q'"]);
    let stop = |c: &str| Options {
        stop_when: vec![c.to_string()],
        ..Options::default()
    };
    let e = sim_err("stop_unknown", stop("a.landed"));
    has(&e, &["--stop-when 'a.landed'", "no variable 'landed'"]);
    let e = sim_err("stop_not_bool", stop("a.out_x"));
    has(
        &e,
        &["a.out_x is Real; a bare name needs a Boolean variable"],
    );
    let e = sim_err("stop_bad_literal", stop("a.out_x>fast"));
    has(
        &e,
        &[
            "--stop-when 'a.out_x>fast'",
            "'fast' is not a finite number",
        ],
    );
    let e = sim_err("stop_bool_order", stop("a.valid>0"));
    has(&e, &["a.valid is Boolean; use == or !="]);
}

fn scenario_err(name: &str, json: &str, file: &str) -> Error {
    let p = scratch(&format!("{name}_file")).join(file);
    std::fs::write(&p, json).unwrap();
    sim_err(
        name,
        Options {
            scenario: Some(p),
            ..Options::default()
        },
    )
}

#[test]
fn bad_scenarios() {
    let ev = |body: &str| format!(r#"{{"events": [{{"time": 1.0, {body}}}]}}"#);
    let e = scenario_err(
        "sc_unknown_model",
        &ev(r#""model": "zz", "variable": "in_x", "action": "override", "value": 1"#),
        "s.json",
    );
    has(
        &e,
        &[
            "scenario",
            "s.json: event 1 (time 1)",
            "unknown instance 'zz'",
        ],
    );
    let e = scenario_err(
        "sc_unknown_var",
        &ev(r#""model": "a", "variable": "in_q", "action": "override", "value": 1"#),
        "s.json",
    );
    has(&e, &["event 1", "no variable 'in_q'"]);
    let e = scenario_err(
        "sc_unknown_action",
        &ev(r#""model": "a", "variable": "in_x", "action": "ramp", "value": 1"#),
        "s.json",
    );
    has(
        &e,
        &["unknown action 'ramp' (known: override, bias, reset)"],
    );
    let e = scenario_err(
        "sc_type",
        &ev(r#""model": "a", "variable": "in_x", "action": "override", "value": true"#),
        "s.json",
    );
    has(
        &e,
        &["type mismatch: a.in_x is Real, and the value true is not"],
    );
    let e = scenario_err(
        "sc_fixed_param",
        &ev(r#""model": "a", "variable": "delay", "action": "override", "value": 1"#),
        "s.json",
    );
    has(
        &e,
        &[
            "a.delay is a parameter (fixed)",
            "only inputs and tunable parameters",
        ],
    );
    let e = scenario_err(
        "sc_no_action",
        &ev(r#""model": "a", "variable": "in_x", "value": 1"#),
        "s.json",
    );
    has(
        &e,
        &["'action' is given neither in the event nor in 'defaults'"],
    );
    let e = scenario_err(
        "sc_typo_key",
        &ev(r#""model": "a", "variable": "in_x", "action": "override", "valeu": 1"#),
        "s.json",
    );
    has(&e, &["unknown field `valeu`"]);
    let e = scenario_err("sc_syntax", r#"{"events": [ {"time": 1.0,"#, "s.json");
    assert_eq!(e.kind, ErrorKind::Syntax);
    has(&e, &["scenario", "s.json", "line 1"]);
    let e = scenario_err("sc_yaml", "events: []", "s.yaml");
    has(&e, &["YAML scenarios are not supported"]);
    let e = sim_err(
        "sc_missing",
        Options {
            scenario: Some(scratch("sc_missing_file").join("none.json")),
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Io);
    has(&e, &["cannot read the scenario", "none.json"]);
}

#[test]
fn an_fmu_error_before_initialization_names_the_instance_the_function_and_the_value() {
    // The Channel refuses a send period outside its range when it is set.
    let e = sim_err(
        "fmu_error_set",
        Options {
            sets: vec!["b.send_period=-1".into()],
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Fmu);
    has(
        &e,
        &[
            "instance 'b' (Channel)",
            "fmi2SetReal(send_period = -1, from --set 'b.send_period=-1')",
            "returned Error before initialization",
        ],
    );
}

#[test]
fn an_fmu_error_in_initialization_names_the_instance_and_the_time() {
    // delay > max_delay is refused when the model initializes.
    let e = sim_err(
        "fmu_error_init",
        Options {
            sets: vec!["c.delay=20".into()],
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Fmu);
    has(
        &e,
        &[
            "instance 'c' (Channel)",
            "InitializationMode returned Error",
        ],
    );
    assert!(
        e.message.contains("during initialization (t = 0 s)") || e.message.contains("at t = 0 s"),
        "{}",
        e.message
    );
}

#[test]
fn an_fmu_refusing_a_parameter_shows_its_own_log_line_in_the_error() {
    // The library user installs the master's capturing logger (the CLI always does).
    assert!(landing_master::fmu_log::install(false));
    let e = sim_err(
        "fmu_error_init_log",
        Options {
            sets: vec!["c.delay=20".into()],
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Fmu);
    has(
        &e,
        &[
            "instance 'c' (Channel)",
            "InitializationMode returned Error",
            ": the FMU logged: \"fmi2ExitInitializationMode: parameter delay = 20 s exceeds max_delay = 10 s",
        ],
    );
    // Only the failing instance's lines, once: a and b logged nothing wrong.
    assert_eq!(
        e.message.matches("the FMU logged").count(),
        1,
        "{}",
        e.message
    );
    assert!(landing_master::fmu_log::take("c").is_empty());
}

#[test]
fn the_cli_shows_the_fmu_log_line_in_the_error_and_echoes_it_with_verbose() {
    let d = folder_system("cli_fmu_log", &data("series.ssd"), &[]);
    let run = |verbose: bool| {
        let mut args = vec![d.to_str().unwrap(), "--set", "c.delay=20"];
        if verbose {
            args.push("--verbose");
        }
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_landing-master"))
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1));
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let line = "fmi2ExitInitializationMode: parameter delay = 20 s exceeds max_delay = 10 s";
    let quiet = run(false);
    assert!(
        quiet.contains("landing-master: error: instance 'c' (Channel): fmi2ExitInitializationMode returned Error")
            && quiet.contains(&format!("the FMU logged: \"{line}")),
        "{quiet}"
    );
    assert!(!quiet.contains("FMU log [c]"), "{quiet}");
    let verbose = run(true);
    assert!(
        verbose.contains(&format!("landing-master: FMU log [c] ERROR: {line}")),
        "{verbose}"
    );
}

#[test]
fn an_fmu_error_during_the_run_names_the_instance_the_function_and_the_time_and_keeps_the_rows() {
    // a -> b with factor 1e308: when a's output becomes 10 (override at 0.5 s), b's input is
    // infinite and the Channel refuses it.
    let text = series_with(
        CONN_AB,
        &CONN_AB.replace(
            "/>",
            r#"><ssc:LinearTransformation factor="1e308"/></ssd:Connection>"#,
        ),
    );
    let d = folder_system("fmu_error_run", &text, &[]);
    let sys = System::load(&d).unwrap();
    let sc = scratch("fmu_error_run_files").join("sc.json");
    std::fs::write(
        &sc,
        r#"{"events": [{"time": 0.5, "model": "a", "variable": "in_x", "action": "override", "value": 10}]}"#,
    )
    .unwrap();
    let csv = scratch("fmu_error_run_out").join("out.csv");
    let mut sim = Simulation::new(
        &sys,
        Options {
            scenario: Some(sc),
            record: vec!["a.out_x".into()],
            output_file: Some(csv.clone()),
            ..Options::default()
        },
    )
    .unwrap();
    let e = sim.run().unwrap_err();
    eprintln!("{e}");
    assert_eq!(e.kind, ErrorKind::Fmu);
    // Gauss-Seidel: b steps right after a in the step that starts at 0.5 s.
    has(
        &e,
        &[
            "instance 'b' (Channel)",
            "fmi2SetReal (connected inputs) returned Error at t = 0.5 s (step 51 of 200)",
        ],
    );
    // The rows up to the failing step are kept, in memory and in the CSV.
    assert_eq!(sim.series().len(), 51);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1 + 51);
    assert!(text.lines().last().unwrap().starts_with("0.5,"));
    // The failed simulation refuses to go on.
    assert!(sim.step().is_err());
    assert!(sim.finish().is_err());
}

#[test]
fn bad_times_and_options() {
    let e = sim_err(
        "bad_stop",
        Options {
            stop_time: Some(0.0),
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Usage);
    has(&e, &["stop time 0 s must be after the start time 0 s"]);
    let e = sim_err(
        "bad_step",
        Options {
            step_size: Some(-0.1),
            ..Options::default()
        },
    );
    has(&e, &["step size -0.1 s must be > 0"]);
    let e = sim_err(
        "bad_decimation",
        Options {
            decimation: 0,
            ..Options::default()
        },
    );
    has(&e, &["--decimation must be at least 1"]);
    // No stop time anywhere.
    let text = data("loop.ssd").replace(r#" stopTime="1""#, "");
    let d = folder_system("no_stop_sys", &text, &[]);
    let sys = System::load(&d).unwrap();
    let e = Simulation::new(&sys, Options::default()).err().unwrap();
    has(&e, &["no stop time: give --stop-time"]);
    // An output file in a folder that does not exist.
    let e = sim_err(
        "bad_output",
        Options {
            output_file: Some(scratch("bad_output_dir").join("no/such/dir/x.csv")),
            ..Options::default()
        },
    );
    assert_eq!(e.kind, ErrorKind::Io);
    has(&e, &["cannot create the output file", "x.csv"]);
}

/// series.ssd (instances c, b, a) with `annotations` as the system's ssd:Annotations content.
fn series_with_annotations(annotations: &str) -> String {
    series_with(
        "  </ssd:System>",
        &format!("    <ssd:Annotations>\n{annotations}    </ssd:Annotations>\n  </ssd:System>"),
    )
}

fn stepping_order(order: &str) -> String {
    format!(
        "      <ssc:Annotation type=\"org.uav-ugv-landing.stepping-order\">\n        \
         <ul:SteppingOrder xmlns:ul=\"urn:uav-ugv-landing:ssp\" order=\"{order}\"/>\n      \
         </ssc:Annotation>\n"
    )
}

#[test]
fn a_malformed_stepping_order_annotation_is_refused_with_one_line() {
    let check = |name: &str, annotations: &str, parts: &[&str]| {
        let text = series_with_annotations(annotations);
        let e = load_err(name, &text);
        assert_eq!(e.kind, ErrorKind::System);
        assert!(!e.message.contains('\n'), "{}", e.message);
        let at = format!(
            "SystemStructure.ssd {}: stepping-order annotation (org.uav-ugv-landing.stepping-order): ",
            line_of(&text, "org.uav-ugv-landing.stepping-order")
        );
        has(&e, &[&at]);
        has(&e, parts);
    };
    check(
        "order_unknown",
        &stepping_order("c,bb,a"),
        &["unknown instance 'bb' (did you mean 'b'?) (instances: c, b, a)"],
    );
    check(
        "order_twice",
        &stepping_order("c,b,c"),
        &["instance 'c' is listed twice"],
    );
    check(
        "order_missing",
        &stepping_order("c,a"),
        &["2 of the 3 instances listed, missing: b; list every instance exactly once"],
    );
    check(
        "order_empty_name",
        &stepping_order("c,,a"),
        &["order=\"c,,a\" has an empty instance name"],
    );
    check(
        "order_no_element",
        "      <ssc:Annotation type=\"org.uav-ugv-landing.stepping-order\"/>\n",
        &[
            "expected one <SteppingOrder order=\"a,b,...\"/> element (namespace urn:uav-ugv-landing:ssp)",
        ],
    );
    check(
        "order_no_attribute",
        &stepping_order("c,b,a").replace(" order=\"c,b,a\"", ""),
        &["<ul:SteppingOrder> has no attribute 'order'"],
    );
    // Two annotations: the second is named, with the line of the first.
    let two = stepping_order("c,b,a") + &stepping_order("a,b,c");
    let text = series_with_annotations(&two);
    let first = line_of(&text, "org.uav-ugv-landing.stepping-order");
    let e = load_err("order_two", &text);
    has(
        &e,
        &[&format!(
            "the system already has one ({first}); give one stepping order"
        )],
    );
    assert!(!e.message.contains('\n'), "{}", e.message);
    // Other annotations of the system are no stepping order.
    let other = "      <ssc:Annotation type=\"org.example.other\"><x/></ssc:Annotation>\n";
    let d = folder_system("order_other", &series_with_annotations(other), &[]);
    assert_eq!(System::load(&d).unwrap().stepping_order, None);
}

#[test]
fn a_bad_order_flag_is_a_usage_error() {
    let order = |names: &str| Options {
        order: Some(names.split(',').map(str::to_string).collect()),
        ..Options::default()
    };
    for (names, want) in [
        (
            "a,bb,c",
            "--order: unknown instance 'bb' (did you mean 'b'?) (instances: c, b, a)",
        ),
        ("a,b,a", "--order: instance 'a' is listed twice"),
        (
            "a,b",
            "--order: 2 of the 3 instances listed, missing: c; list every instance exactly once",
        ),
    ] {
        let e = sim_err("order_flag", order(names));
        assert_eq!(e.kind, ErrorKind::Usage);
        assert_eq!(e.message, want);
    }
}

/// Channel.fmu with its library replaced by `so` (None: removed).
fn channel_with_library(name: &str, so: Option<&[u8]>) -> std::path::PathBuf {
    use std::io::{Read, Write};
    let src = std::fs::File::open(channel_fmu()).unwrap();
    let mut z = zip::ZipArchive::new(src).unwrap();
    let p = scratch(name).join("Channel.fmu");
    let mut w = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    for i in 0..z.len() {
        let mut f = z.by_index(i).unwrap();
        let entry = f.name().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if entry == "binaries/linux64/Channel.so" {
            match so {
                Some(b) => bytes = b.to_vec(),
                None => continue,
            }
        }
        w.start_file(entry, opts).unwrap();
        w.write_all(&bytes).unwrap();
    }
    w.finish().unwrap();
    p
}

/// A truncated library inside a valid .fmu used to kill the master with SIGBUS when dlopen mapped
/// segments past the end of the file: now it is refused before it is loaded, naming the file.
#[test]
fn a_truncated_or_missing_library_is_refused_before_it_is_loaded() {
    let so = zip_entry_bytes(&channel_fmu(), "binaries/linux64/Channel.so");
    for (name, cut, expect) in [
        ("half", so.len() / 2, "truncated: segment"),
        ("most", so.len() - 100, "truncated"),
        ("header", 40, "shorter than an ELF header"),
    ] {
        let fmu = channel_with_library(&format!("elf_{name}"), Some(&so[..cut]));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_landing-master"))
            .arg(&fmu)
            .args(["--stop-time", "0.1"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(1),
            "{name}: exit 1, not a signal: {err}"
        );
        assert!(
            err.contains("binaries/linux64/Channel.so cannot be loaded") && err.contains(expect),
            "{name}: {err}"
        );
        assert!(err.contains("Channel.fmu"), "{name}: names the file: {err}");
    }
    let fmu = channel_with_library("elf_missing", None);
    let e = System::load(&fmu).expect_err("no linux64 library");
    has(
        &e,
        &["has no binaries/linux64/Channel.so", "binaries for: none"],
    );
}

fn zip_entry_bytes(path: &std::path::Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut f = z.by_name(name).unwrap();
    let mut b = Vec::new();
    f.read_to_end(&mut b).unwrap();
    b
}

/// SSD and SSV files of a version other than SSP 1.0 are refused with a clear message (a
/// version="9.9" was accepted silently).
#[test]
fn an_unsupported_ssp_version_is_refused() {
    let text = data("series.ssd");
    let tag = "<ssd:SystemStructureDescription version=\"1.0\"";
    assert!(text.contains(tag));
    let bad = text.replacen(tag, "<ssd:SystemStructureDescription version=\"9.9\"", 1);
    let e = load_err("ssd_version", &bad);
    has(
        &e,
        &[
            "SystemStructure.ssd line",
            "<ssd:SystemStructureDescription> version=\"9.9\" is not supported",
            "reads SSP 1.0",
        ],
    );
    let none = text.replacen(tag, "<ssd:SystemStructureDescription", 1);
    let e = load_err("ssd_no_version", &none);
    has(&e, &["has no version attribute"]);
    let sys = load_folder("ssv_version", "series.ssd");
    let ssv = scratch("ssv_version_file").join("p.ssv");
    std::fs::write(
        &ssv,
        data("b.ssv").replacen(
            "<ssv:ParameterSet version=\"1.0\"",
            "<ssv:ParameterSet version=\"2.0\"",
            1,
        ),
    )
    .unwrap();
    let e = sys.load_ssv(&ssv).unwrap_err();
    has(
        &e,
        &[
            "p.ssv line",
            "<ssv:ParameterSet> version=\"2.0\" is not supported",
        ],
    );
}

/// Absurd numbers in messages stay short: 1e300 is written 1e300, not 301 digits, in the
/// master's lines and in the FMU's (the layer shortens long numbers in every log message).
#[test]
fn absurd_values_are_written_short_in_messages() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_landing-master"))
        .arg(channel_fmu())
        .args([
            "--set",
            "delay=1e300",
            "--stop-time",
            "1",
            "--log-level",
            "info",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("set delay = 1e300 (--set"), "{err}");
    assert!(
        err.contains("parameter delay = 1e300 s"),
        "the FMU's line: {err}"
    );
    assert!(
        !err.contains("00000000000000000000"),
        "no long digit runs: {err}"
    );
}
