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
    let alg = help.find("--algorithm A").unwrap();
    let order = help.find("--order a,b,c").unwrap();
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
