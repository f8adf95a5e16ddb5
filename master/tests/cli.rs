//! The command line: flags, exit status, summary on stdout, CSV and JSON files, error messages.

mod common;

use std::process::{Command, Output};

use common::*;

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_landing-master"))
        .args(args)
        .output()
        .expect("run landing-master")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn help_and_usage_errors() {
    let o = cli(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let help = text(&o.stdout);
    for flag in [
        "--stop-time",
        "--step-size",
        "--start-time",
        "--output-file",
        "--algorithm",
        "--order",
        "--ssv",
        "--set",
        "--stop-when",
        "--scenario",
        "--record",
        "--record-all-outputs",
        "--decimation",
        "--summary-json",
    ] {
        assert!(help.contains(flag), "{flag}");
    }
    // The Jacobi note is under --algorithm; --order names its default.
    let alg = help.find("--algorithm <A>").unwrap();
    let order = help.find("--order <a,b,c>").unwrap();
    assert!(
        help[alg..order].contains("every connection lagged one step"),
        "{help}"
    );
    assert!(
        help[order..].contains("stepping-order annotation (org.uav-ugv-landing.stepping-order)"),
        "{help}"
    );
    let o = cli(&[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no SYSTEM given"));
    let o = cli(&["x.ssp", "--frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("unknown flag '--frobnicate'"));
    let o = cli(&["x.ssp", "--stop-time", "soon"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--stop-time: 'soon' is not a number"));
    let o = cli(&["x.ssp", "--algorithm=seidel"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("unknown algorithm 'seidel'"));
    let o = cli(&["x.ssp", "--stop-time"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--stop-time needs a value"));
    let o = cli(&["a.ssp", "b.ssp"]);
    assert_eq!(o.status.code(), Some(2));
    let o = cli(&["/no/such/system.ssp"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("system /no/such/system.ssp does not exist"));
}

#[test]
fn a_run_prints_the_summary_and_writes_csv_and_json() {
    let d = folder_system("cli_run", &data("series.ssd"), &[]);
    let out = scratch("cli_run_out");
    let csv = out.join("r.csv");
    let json = out.join("s.json");
    let sc = data_path("step_at_1s.json");
    let o = cli(&[
        d.to_str().unwrap(),
        "--stop-when",
        "c.out_x>3",
        "--scenario",
        sc.to_str().unwrap(),
        &format!("--output-file={}", csv.display()),
        "--decimation",
        "10",
        "--summary-json",
        json.to_str().unwrap(),
        "--set",
        "a.seed=5",
    ]);
    let stdout = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        stdout.contains("stop reason       'c.out_x>3' at t = 1.01 s (step 101)"),
        "{stdout}"
    );
    assert!(stdout.contains("steps             101"), "{stdout}");
    assert!(stdout.contains("algorithm         gauss-seidel, step 0.01 s, t = 0 .. 2 s"));
    // Default recording with --output-file: every output of every instance, SSD order.
    let csv_text = std::fs::read_to_string(&csv).unwrap();
    let header = csv_text.lines().next().unwrap();
    assert!(header.starts_with("time,c.out_x,c.out_y,"), "{header}");
    // Rows: t0, steps 10, 20, ..., 100, and the stop row at step 101.
    assert_eq!(csv_text.lines().count(), 1 + 1 + 10 + 1);
    assert!(csv_text.lines().last().unwrap().starts_with("1.01,5.0,"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["steps"], 101);
    assert_eq!(v["stop_reason"], "condition");
    assert_eq!(v["fired"][0]["condition"], "c.out_x>3");
    assert_eq!(v["fired"][0]["step"], 101);
    assert_eq!(v["events_applied"], 1);
    assert_eq!(v["rows_written"], 12);
    assert!(v["steps_per_s"].as_f64().unwrap() > 0.0);
    assert!(v["real_time_factor"].as_f64().unwrap() > 0.0);
}

#[test]
fn verbose_prints_the_order_and_the_lagged_connections() {
    let d = folder_system("cli_verbose", &data("loop.ssd"), &[]);
    let o = cli(&[d.to_str().unwrap(), "--stop-time", "0.05", "-v"]);
    assert_eq!(o.status.code(), Some(0));
    let err = text(&o.stderr);
    assert!(err.contains("Gauss-Seidel order: a -> b"), "{err}");
    assert!(err.contains("lagged edges (one step): b -> a"), "{err}");
    assert!(err.contains("set a.send_period = 0.01"), "{err}");
}

#[test]
fn an_fmu_error_exits_1_keeps_the_csv_and_writes_the_error_json() {
    let d = folder_system("cli_fmu_error", &data("series.ssd"), &[]);
    let out = scratch("cli_fmu_error_out");
    let csv = out.join("r.csv");
    let json = out.join("s.json");
    let o = cli(&[
        d.to_str().unwrap(),
        "--set",
        "c.delay=20",
        "--output-file",
        csv.to_str().unwrap(),
        "--summary-json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(
        err.contains("landing-master: error: instance 'c' (Channel): fmi2ExitInitializationMode returned Error"),
        "{err}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["error_kind"], "Fmu");
    assert!(v["error"].as_str().unwrap().contains("instance 'c'"));
    // The header was written before the failure; nothing else was lost.
    assert!(std::fs::read_to_string(&csv).unwrap().starts_with("time,"));
}

#[test]
fn an_fmu_error_during_the_run_reports_the_rows_kept() {
    let conn = r#"<ssd:Connection startElement="a" startConnector="out_x" endElement="b" endConnector="in_x"/>"#;
    let ssd = data("series.ssd").replace(
        conn,
        &conn.replace(
            "/>",
            r#"><ssc:LinearTransformation factor="1e308"/></ssd:Connection>"#,
        ),
    );
    let d = folder_system("cli_run_error", &ssd, &[]);
    let out = scratch("cli_run_error_out");
    let csv = out.join("r.csv");
    let sc = data_path("step_at_1s.json");
    let o = cli(&[
        d.to_str().unwrap(),
        "--scenario",
        sc.to_str().unwrap(),
        "--algorithm",
        "jacobi",
        "--output-file",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    // Jacobi: b sees a's new output one step later than Gauss-Seidel would.
    assert!(
        err.contains("instance 'b' (Channel): fmi2SetReal (connected inputs) returned Error at t = 1.01 s (step 102 of 200)"),
        "{err}"
    );
    assert!(
        err.contains("(the 102 rows recorded up to the error are in"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        1 + 102
    );
}

/// `landing-master fmus/Landing.ssp` without `--order` steps in the order of the SSD's annotation,
/// says so in its summary, and runs bitwise as with that order given as `--order`; the order
/// derived from the connections is another one and gives another run.
#[test]
fn the_landing_system_steps_in_its_annotated_order_by_default() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let ssp = root.join("fmus/Landing.ssp");
    assert!(
        ssp.is_file(),
        "{} is missing: run scripts/package",
        ssp.display()
    );
    let ssd_file = root.join("fmus/landing/SystemStructure.ssd");
    let ssd = landing_master::ssp::parse_ssd(
        &std::fs::read_to_string(&ssd_file).unwrap(),
        "SystemStructure.ssd",
    )
    .unwrap();
    let want = ssd
        .stepping_order
        .expect("fmus/landing/SystemStructure.ssd carries a stepping-order annotation")
        .names;
    let out = scratch("cli_landing_order");
    let run = |name: &str, extra: &[&str]| {
        let csv = out.join(format!("{name}.csv"));
        let json = out.join(format!("{name}.json"));
        let mut args = vec![
            ssp.to_str().unwrap().to_string(),
            "--stop-time".into(),
            "3".into(),
            "--output-file".into(),
            csv.to_str().unwrap().into(),
            "--summary-json".into(),
            json.to_str().unwrap().into(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = cli(&a);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        (text(&o.stdout), v, std::fs::read(&csv).unwrap())
    };
    let (stdout, v, default_csv) = run("default", &[]);
    assert_eq!(v["order"], serde_json::json!(want));
    assert_eq!(v["order_source"], "ssd-annotation");
    let line = format!(
        "order             {} (the SSD's stepping-order annotation)\n",
        want.join(" -> ")
    );
    assert!(stdout.contains(&line), "{stdout}");
    let (_, v, flag_csv) = run("flag", &["--order", &want.join(",")]);
    assert_eq!(v["order_source"], "flag");
    assert!(
        default_csv == flag_csv,
        "the default run differs from --order"
    );
    // Not vacuous: the connections give another order, and another run.
    let sys = landing_master::System::load(&ssp).unwrap();
    let edges: Vec<(usize, usize)> = sys
        .connections
        .iter()
        .map(|c| (c.from.comp, c.to.comp))
        .collect();
    let derived: Vec<String> = landing_master::order::gauss_seidel(sys.components.len(), &edges)
        .order
        .iter()
        .map(|&c| sys.components[c].name.clone())
        .collect();
    assert_ne!(derived, want);
    let (_, _, derived_csv) = run("derived", &["--order", &derived.join(",")]);
    assert!(
        default_csv != derived_csv,
        "the derived order gives the same run"
    );
}

#[test]
fn a_malformed_stepping_order_annotation_exits_1_with_one_error_line() {
    let ssd = data("series.ssd").replacen(
        "  </ssd:System>",
        r#"    <ssd:Annotations>
      <ssc:Annotation type="org.uav-ugv-landing.stepping-order">
        <ul:SteppingOrder xmlns:ul="urn:uav-ugv-landing:ssp" order="c,b,b"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>"#,
        1,
    );
    let d = folder_system("cli_bad_annotation", &ssd, &[]);
    let o = cli(&[d.to_str().unwrap(), "--stop-time", "0.1"]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("landing-master: error: ")
            && err.contains(
                "stepping-order annotation (org.uav-ugv-landing.stepping-order): instance 'b' is \
                 listed twice"
            ),
        "{err}"
    );
}

fn landing_ssp() -> std::path::PathBuf {
    let ssp = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/Landing.ssp");
    assert!(
        ssp.is_file(),
        "{} is missing: run scripts/package",
        ssp.display()
    );
    ssp
}

/// The summary without the lines that depend on the wall clock.
fn without_wall_clock(stdout: &str) -> String {
    stdout
        .lines()
        .filter(|l| {
            !(l.starts_with("wall time") || l.starts_with("steps/s") || l.starts_with("real-time"))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn inspect_prints_instances_connectors_parameters_connections_and_the_order() {
    let ssp = landing_ssp();
    let o = cli(&["inspect", ssp.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let sys = landing_master::System::load(&ssp).unwrap();
    assert!(
        out.contains(&format!("instances ({}):", sys.components.len())),
        "{out}"
    );
    for c in &sys.components {
        let m = &sys.models[c.model];
        let line = out
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{} ", c.name)))
            .unwrap_or_else(|| panic!("no line for instance {}: {out}", c.name));
        for part in [&m.source, &m.model_name, &m.guid] {
            assert!(line.contains(part.as_str()), "{line}");
        }
    }
    // Connectors with causality, type and unit (from the model description).
    let section = |title: &str| {
        let start = out.find(title).unwrap_or_else(|| panic!("{title}: {out}"));
        let rest = &out[start..];
        rest[..rest[1..].find("\n\n").map_or(rest.len(), |e| e + 1)].to_string()
    };
    let ugv_conn = section("connectors of ugv (causality, type, unit):");
    assert!(
        ugv_conn
            .lines()
            .any(|l| l.split_whitespace().collect::<Vec<_>>() == ["output", "Real", "dx_td", "m"]),
        "{ugv_conn}"
    );
    assert!(
        ugv_conn
            .lines()
            .any(|l| l.split_whitespace().collect::<Vec<_>>()
                == ["output", "Boolean", "landed", "-"]),
        "{ugv_conn}"
    );
    // Parameters: the model description's start, then the SSD's value and where it comes from.
    let binding = &sys.parameters[0];
    let comp = &sys.components[binding.target.comp].name;
    let var = sys.var(binding.target);
    let params = section(&format!("parameters of {comp} "));
    let line = params
        .lines()
        .find(|l| l.split_whitespace().next() == Some(var.name.as_str()))
        .unwrap_or_else(|| panic!("{}: {params}", var.name));
    let last = sys
        .parameters
        .iter()
        .rev()
        .find(|a| a.target == binding.target)
        .unwrap();
    assert!(
        line.contains(var.start.as_deref().unwrap())
            && line.contains(&format!("; {} ({})", last.value, last.origin)),
        "{line}"
    );
    // Every connection, and the default order with where it comes from.
    assert!(
        out.contains(&format!("connections ({}):", sys.connections.len())),
        "{out}"
    );
    for c in &sys.connections {
        assert!(
            out.contains(&format!(
                "  {} -> {}",
                sys.name_of(c.from),
                sys.name_of(c.to)
            )),
            "{out}"
        );
    }
    let want: Vec<&str> = sys
        .stepping_order
        .as_ref()
        .unwrap()
        .iter()
        .map(|&i| sys.components[i].name.as_str())
        .collect();
    assert!(
        out.contains(&format!(
            "  default  {} (the SSD's stepping-order annotation, org.uav-ugv-landing.stepping-order)",
            want.join(" -> ")
        )),
        "{out}"
    );
    // Without the annotation: the derived order, and it says so.
    let d = folder_system("cli_inspect", &data("series.ssd"), &[]);
    let o = cli(&["inspect", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains(
            "  default  a -> b -> c (derived from the connections; the SSD has no stepping-order annotation)"
        ),
        "{}",
        text(&o.stdout)
    );
    let o = cli(&["inspect", "/no/such/system.ssp"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("system /no/such/system.ssp does not exist"));
    let o = cli(&["inspect"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no SYSTEM given"));
}

#[test]
fn progress_lines_go_to_stderr_and_change_nothing_else() {
    let ssp = landing_ssp();
    let out = scratch("cli_progress");
    // About 500000 steps: several seconds at this master's speed (about 1000x real time), so past
    // the 1 s delay of the first progress line.
    let run = |name: &str, flag: &[&str]| {
        let csv = out.join(format!("{name}.csv"));
        let mut args = vec![
            ssp.to_str().unwrap(),
            "--stop-time",
            "5000",
            "--record",
            "ugv.*",
            "--decimation",
            "100",
            "--output-file",
            csv.to_str().unwrap(),
        ];
        args.extend(flag);
        let o = cli(&args);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let stdout = text(&o.stdout).replace(csv.to_str().unwrap(), "CSV");
        (stdout, text(&o.stderr), std::fs::read(&csv).unwrap())
    };
    let (out_p, err_p, csv_p) = run("progress", &["--progress"]);
    let (out_n, err_n, csv_n) = run("none", &["--progress", "--no-progress"]);
    let lines: Vec<&str> = err_p
        .lines()
        .filter(|l| l.starts_with("landing-master: t = "))
        .collect();
    assert!(!lines.is_empty(), "no progress line: {err_p}");
    assert!(
        lines[0].contains(" / 5000 s (") && lines[0].contains("x real time, ETA "),
        "{}",
        lines[0]
    );
    assert!(!err_n.contains("landing-master: t = "), "{err_n}");
    assert_eq!(err_p.lines().count(), lines.len(), "{err_p}");
    assert_eq!(without_wall_clock(&out_p), without_wall_clock(&out_n));
    assert!(csv_p == csv_n, "--progress changed the CSV");
}

#[test]
fn a_timeout_stops_the_run_exits_3_and_keeps_the_rows_and_the_summary() {
    let ssp = landing_ssp();
    let out = scratch("cli_timeout");
    let csv = out.join("r.csv");
    let json = out.join("s.json");
    let o = cli(&[
        ssp.to_str().unwrap(),
        "--stop-time",
        "100000",
        "--record",
        "ugv.dx",
        "--output-file",
        csv.to_str().unwrap(),
        "--summary-json",
        json.to_str().unwrap(),
        "--timeout",
        "0.3",
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(
            "landing-master: error: the wall-clock limit --timeout 0.3 s was reached at t = "
        ) && err.contains("of 10000000); the run stopped there; the ")
            && err.contains(" rows recorded are in "),
        "{err}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["stop_reason"], "interrupted");
    assert_eq!(v["interrupted"], "the wall-clock limit --timeout 0.3 s");
    let steps = v["steps"].as_u64().unwrap();
    assert!(steps > 0 && steps < 10_000_000, "{steps}");
    let end = v["end_time"].as_f64().unwrap();
    // Every step recorded, and the last row is that of the step at which the run stopped.
    let text_csv = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text_csv.lines().skip(1).collect();
    assert_eq!(rows.len() as u64, 1 + steps);
    assert_eq!(v["rows_written"].as_u64().unwrap(), 1 + steps);
    let last_t: f64 = rows
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    // The time column is written to the step's resolution (record.rs, `format_time`: float noise
    // such as 178.45000000000002 shows as 178.45), so the last row is identified by its step.
    assert_eq!((last_t / 0.01).round() as u64, steps, "{last_t} {end}");
    assert_eq!((end / 0.01).round() as u64, steps, "{end}");
    let stdout = text(&o.stdout);
    assert!(
        stdout.contains("stop reason       interrupted at t = ")
            && stdout.contains(": the wall-clock limit --timeout 0.3 s"),
        "{stdout}"
    );
    let o = cli(&[ssp.to_str().unwrap(), "--timeout", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--timeout: '-1' is not a positive number of seconds"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn log_level_chooses_what_goes_to_stderr() {
    // A warning of the master (the last step is shorter) and a run that succeeds.
    let d = folder_system("cli_log_level", &data("loop.ssd"), &[]);
    let run = |extra: &[&str]| {
        let mut args = vec![d.to_str().unwrap(), "--stop-time", "0.055"];
        args.extend(extra);
        let o = cli(&args);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        text(&o.stderr)
    };
    let warning = "landing-master: warning: the stop time is not a whole number of steps";
    let order = "Gauss-Seidel order: a -> b";
    let default = run(&[]);
    assert!(
        default.contains(warning) && !default.contains(order),
        "{default}"
    );
    assert_eq!(run(&["--log-level", "warning"]), default);
    assert_eq!(run(&["--log-level", "error"]), "");
    let info = run(&["--log-level", "info"]);
    assert!(info.contains(warning) && info.contains(order), "{info}");
    assert!(run(&["-v"]).contains(order));
    // --log-level wins over -v.
    assert_eq!(run(&["-v", "--log-level", "error"]), "");
    // The FMU's own log lines: from info up; always in the error message.
    let d = folder_system("cli_log_level_fmu", &data("series.ssd"), &[]);
    let fail = |extra: &[&str]| {
        let mut args = vec![d.to_str().unwrap(), "--set", "c.delay=20"];
        args.extend(extra);
        let o = cli(&args);
        assert_eq!(o.status.code(), Some(1));
        text(&o.stderr)
    };
    let echo = "landing-master: FMU log [c] ERROR: fmi2ExitInitializationMode: parameter delay";
    for level in ["error", "warning"] {
        let err = fail(&["--log-level", level]);
        assert!(!err.contains(echo), "{level}: {err}");
        assert!(
            err.contains("the FMU logged: \"fmi2ExitInitializationMode"),
            "{err}"
        );
    }
    for level in ["info", "debug"] {
        let err = fail(&["--log-level", level]);
        assert!(err.contains(echo), "{level}: {err}");
    }
    let o = cli(&[d.to_str().unwrap(), "--log-level", "loud"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr)
            .contains("--log-level: unknown value 'loud' (known: error, warning, info, debug)"),
        "{}",
        text(&o.stderr)
    );
}

/// The `landing-master ...` command lines of a Markdown file's code blocks (continuation lines
/// joined), as words (single quotes removed), after the program name.
fn readme_examples(markdown: &str) -> Vec<Vec<String>> {
    let mut lines = Vec::new();
    let mut in_code = false;
    let mut current = String::new();
    for l in markdown.lines() {
        if l.trim_start().starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if !in_code {
            continue;
        }
        if !current.is_empty() || l.contains("landing-master ") {
            let part = l.trim();
            if let Some(head) = part.strip_suffix('\\') {
                current.push_str(head);
                current.push(' ');
                continue;
            }
            current.push_str(part);
            lines.push(std::mem::take(&mut current));
        }
    }
    let prefixes = [
        "cargo run --release -p landing-master -- ",
        "target/release/landing-master ",
        "landing-master ",
    ];
    lines
        .iter()
        .filter_map(|l| {
            let rest = prefixes.iter().find_map(|p| l.strip_prefix(p))?;
            // The usage line (`landing-master SYSTEM [FLAGS]`) is not an example.
            if rest.contains("SYSTEM") {
                return None;
            }
            Some(
                rest.split_whitespace()
                    .map(|w| w.trim_matches('\'').to_string())
                    .collect(),
            )
        })
        .collect()
}

/// Every `landing-master` example of master/README.md, README.md and `--help` runs (from the
/// workspace root, 1 s of simulated time, output files in a scratch folder), and the files it
/// reads exist.
#[test]
fn the_readme_examples_run() {
    landing_ssp();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = scratch("cli_readme");
    let mut n = 0;
    let help = text(&cli(&["--help"]).stdout);
    let help_examples = format!("```\n{}\n```\n", &help[help.find("EXAMPLES:").unwrap()..]);
    for readme in ["master/README.md", "README.md", "--help"] {
        let markdown = match readme {
            "--help" => help_examples.clone(),
            f => std::fs::read_to_string(root.join(f)).unwrap(),
        };
        let examples = readme_examples(&markdown);
        assert!(!examples.is_empty(), "no example in {readme}");
        for (k, words) in examples.iter().enumerate() {
            let mut args: Vec<String> = Vec::new();
            let mut it = words.iter();
            while let Some(w) = it.next() {
                args.push(w.clone());
                if w == "--output-file" || w == "--summary-json" {
                    let v = it.next().unwrap();
                    let name = std::path::Path::new(v).file_name().unwrap();
                    args.push(
                        out.join(format!("{k}-{}", name.to_str().unwrap()))
                            .display()
                            .to_string(),
                    );
                } else if w == "--ssv" || w == "--scenario" || w == "--input-file" {
                    let v = it.next().unwrap();
                    assert!(root.join(v).is_file(), "{readme}: {v} does not exist");
                    args.push(v.clone());
                }
            }
            let sys = args
                .iter()
                .find(|a| !a.starts_with('-') && a.as_str() != "inspect")
                .unwrap();
            assert!(root.join(sys).exists(), "{readme}: {sys} does not exist");
            if args[0] != "inspect" {
                args.extend(["--stop-time".to_string(), "1".to_string()]);
            }
            let o = Command::new(env!("CARGO_BIN_EXE_landing-master"))
                .current_dir(&root)
                .args(&args)
                .output()
                .unwrap();
            assert_eq!(
                o.status.code(),
                Some(0),
                "{readme}: landing-master {}: {}",
                words.join(" "),
                text(&o.stderr)
            );
            n += 1;
        }
    }
    assert!(n >= 8, "{n} examples");
}

/// An FMU's fmi2Discard with fmi2Terminated = true ends the run normally, as FMPy ends it: exit 0,
/// the row of the completed step, the landing report, and the summary (text and JSON) names the
/// instance that ended it, when and why.
#[test]
fn an_fmu_that_ends_the_simulation_ends_the_run_with_exit_0_and_the_report() {
    let out = scratch("cli_terminated");
    let csv = out.join("landing.csv");
    let json = out.join("summary.json");
    let o = cli(&[
        landing_ssp().to_str().unwrap(),
        "--set",
        "aircraft.h_crash=14",
        "--stop-time",
        "60",
        "--output-file",
        csv.to_str().unwrap(),
        "--summary-json",
        json.to_str().unwrap(),
    ]);
    let stdout = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{stdout}\n{}", text(&o.stderr));
    assert!(
        stdout.contains("stop reason       instance 'aircraft' ended the simulation at t = ")
            && stdout.contains("aircraft hit the ground"),
        "{stdout}"
    );
    assert!(
        stdout.contains("landing:\n  landed                 no"),
        "{stdout}"
    );
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(j["stop_reason"], "terminated");
    assert_eq!(j["terminated"]["instance"], "aircraft");
    let t_end = j["terminated"]["time"].as_f64().unwrap();
    assert!(t_end > 1.0 && t_end < 60.0, "{t_end}");
    assert!(
        j["terminated"]["message"]
            .as_str()
            .unwrap()
            .contains("below h_crash = 14 m")
    );
    // The last row is the step in which the aircraft ended the run.
    let rows = std::fs::read_to_string(&csv).unwrap();
    let last: f64 = rows
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let end = j["end_time"].as_f64().unwrap();
    assert_eq!(last, end);
    assert!(
        last >= t_end && last - t_end < 0.01 + 1e-9,
        "{last} vs {t_end}"
    );
    assert_eq!(
        j["steps"].as_u64().unwrap() as usize + 1,
        rows.lines().count() - 1
    );
}

/// `cli` with a deadline: a run that has not ended within `limit` is killed and the test fails (a
/// hang detector, not a speed target).
fn cli_within(args: &[&str], limit: std::time::Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_landing-master"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("landing-master {args:?} did not end within {limit:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// Time grids at the edges: a step longer than the span is one step of the span (it sent h = 0
/// after a negative 20-digit "last step"), and a step count that cannot be counted or points that
/// are not distinct are usage errors (they ran forever), with short numbers in the messages.
#[test]
fn absurd_time_grids_are_one_step_or_a_usage_error() {
    let fmu = channel_fmu();
    let fmu = fmu.to_str().unwrap();
    let out = scratch("cli_grid");
    let csv = out.join("one.csv");
    let limit = std::time::Duration::from_secs(60);
    let o = cli_within(
        &[
            fmu,
            "--step-size",
            "1e9",
            "--stop-time",
            "1",
            "--output-file",
            csv.to_str().unwrap(),
        ],
        limit,
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("steps             1\n"));
    assert!(
        text(&o.stderr).contains("the last step is 1 s"),
        "{}",
        text(&o.stderr)
    );
    let rows = std::fs::read_to_string(&csv).unwrap();
    let times: Vec<&str> = rows
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times, ["0", "1"]);
    for (args, expect) in [
        (
            &["--step-size", "1e-300", "--stop-time", "1"][..],
            "step size 1e-300 s from 0 s to 1 s is 1.000e300 steps",
        ),
        (&["--stop-time", "1e300"][..], "is 1.000e302 steps"),
        (
            &[
                "--start-time",
                "1e9",
                "--stop-time",
                "1000000001",
                "--step-size",
                "1e-8",
            ][..],
            "would not be distinct in double precision",
        ),
    ] {
        let mut a = vec![fmu];
        a.extend_from_slice(args);
        let o = cli_within(&a, limit);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(expect), "{args:?}: {err}");
        assert!(err.len() < 300, "{args:?}: a short message: {err}");
    }
}

/// SIGINT and SIGTERM end a run between two steps: the summary is printed, the rows so far are in
/// the file, exit status 130, and the FMUs' extracted folders are gone (they stayed in the temp
/// folder when the signal killed the master).
#[test]
fn a_signal_ends_the_run_cleanly_and_removes_the_extracted_fmus() {
    for signal in ["INT", "TERM"] {
        let tmp = scratch(&format!("cli_signal_{signal}"));
        let csv = tmp.join("rows.csv");
        let tmpdir = tmp.join("tmp");
        std::fs::create_dir_all(&tmpdir).unwrap();
        let child = Command::new(env!("CARGO_BIN_EXE_landing-master"))
            .args([landing_ssp().to_str().unwrap(), "--stop-time", "100000"])
            .args(["--output-file", csv.to_str().unwrap()])
            .env("TMPDIR", &tmpdir)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until the run is stepping (rows are being written).
        let start = std::time::Instant::now();
        while std::fs::metadata(&csv).map(|m| m.len()).unwrap_or(0) < 10_000 {
            assert!(start.elapsed().as_secs() < 60, "the run did not start");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        assert!(
            std::fs::read_dir(&tmpdir).unwrap().count() > 0,
            "the FMUs are extracted under TMPDIR while the run is going"
        );
        let k = Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(k.success());
        let o = child.wait_with_output().unwrap();
        let (out, err) = (text(&o.stdout), text(&o.stderr));
        assert_eq!(o.status.code(), Some(130), "SIG{signal}: {out}\n{err}");
        assert!(
            out.contains("stop reason       interrupted at t = "),
            "{out}"
        );
        assert!(err.contains("interrupted by a signal at t = "), "{err}");
        let left: Vec<_> = std::fs::read_dir(&tmpdir).unwrap().collect();
        assert!(
            left.is_empty(),
            "SIG{signal}: left in the temp folder: {left:?}"
        );
        let rows = std::fs::read_to_string(&csv).unwrap();
        assert!(rows.lines().count() > 2 && rows.ends_with('\n'));
    }
}

/// A closed stdout or stderr (`landing-master ... | head -1`, `2>&-`) is not a crash: the run
/// completes with exit 0 and no panic (print! and eprintln! panicked with a backtrace).
#[test]
fn a_closed_stdout_or_stderr_is_not_a_crash() {
    let fmu = channel_fmu();
    for closed in ["stdout", "stderr"] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_landing-master"));
        // A warning on stderr (the last step is shorter) and the summary on stdout.
        cmd.arg(&fmu)
            .args(["--stop-time", "1", "--step-size", "0.3"]);
        if closed == "stderr" {
            // And the library's own lines: the plan, every start value, the FMUs' log lines.
            cmd.arg("-v");
        }
        let (out, err) = if closed == "stdout" {
            (std::process::Stdio::piped(), std::process::Stdio::piped())
        } else {
            (std::process::Stdio::null(), std::process::Stdio::piped())
        };
        let mut child = cmd.stdout(out).stderr(err).spawn().unwrap();
        // Close the reading end at once: every write of the child meets a broken pipe.
        let err_pipe = if closed == "stdout" {
            drop(child.stdout.take());
            child.stderr.take()
        } else {
            drop(child.stderr.take());
            None
        };
        let status = child.wait().unwrap();
        let err_text = err_pipe
            .map(|mut p| {
                let mut s = String::new();
                std::io::Read::read_to_string(&mut p, &mut s).unwrap();
                s
            })
            .unwrap_or_default();
        assert_eq!(status.code(), Some(0), "closed {closed}: {err_text}");
        assert!(
            !err_text.contains("panicked"),
            "closed {closed}: {err_text}"
        );
    }
}

/// `--profile` adds the time inside the FMI calls of the steps to the summary (text and JSON), per
/// instance and call kind, and changes nothing else: the CSV is the same bytes as without it, and
/// a run without it has no `fmi_profile`.
#[test]
fn profile_times_the_fmi_calls_and_changes_no_result() {
    let d = folder_system("cli_profile", &data("series.ssd"), &[]);
    let out = scratch("cli_profile_out");
    let run = |name: &str, extra: &[&str]| {
        let csv = out.join(format!("{name}.csv"));
        let json = out.join(format!("{name}.json"));
        let mut args = vec![
            d.to_str().unwrap().to_string(),
            "--stop-time".into(),
            "2".into(),
            format!("--output-file={}", csv.display()),
            format!("--summary-json={}", json.display()),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = cli(&argv);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        (std::fs::read(&csv).unwrap(), v, text(&o.stdout))
    };
    let (plain_csv, plain, _) = run("plain", &[]);
    let (prof_csv, prof, stdout) = run("profiled", &["--profile"]);
    assert!(plain_csv == prof_csv, "the CSV changed with --profile");
    assert!(plain.get("fmi_profile").is_none());
    let p = &prof["fmi_profile"];
    let instances: Vec<&String> = p["do_step_s"].as_object().unwrap().keys().collect();
    assert_eq!(instances.len(), 3, "{p}");
    for kind in ["do_step_s", "get_s", "set_s", "observer_get_s"] {
        for (name, s) in p[kind].as_object().unwrap() {
            let s = s.as_f64().unwrap();
            assert!(s >= 0.0 && s.is_finite(), "{kind} {name} {s}");
        }
    }
    let floor = p["floor_s"].as_f64().unwrap();
    let sum = p["do_step_total_s"].as_f64().unwrap()
        + p["get_total_s"].as_f64().unwrap()
        + p["set_total_s"].as_f64().unwrap();
    assert!((floor - sum).abs() <= 1e-12 * sum.max(1.0), "{floor} {sum}");
    assert!(floor > 0.0 && floor <= prof["wall_time_s"].as_f64().unwrap());
    // Every step: three doSteps and three output reads; sets only for the connected instances.
    assert!(p["calls"].as_u64().unwrap() >= 200 * 6, "{p}");
    assert!(stdout.contains("inside FMI calls  "), "{stdout}");
}
