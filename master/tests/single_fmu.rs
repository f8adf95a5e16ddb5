//! A single `.fmu` as the system, and input files (`--input-file`): names without the instance
//! prefix, the FMU's DefaultExperiment, FMPy's interpolation of inputs, and refused input files.

mod common;

use std::path::PathBuf;

use common::*;
use landing_master::{Options, Simulation, System};

fn channel() -> System {
    System::load(channel_fmu()).unwrap_or_else(|e| panic!("{e}"))
}

fn input_file(test: &str, text: &str) -> PathBuf {
    let p = scratch(test).join("in.csv");
    std::fs::write(&p, text).unwrap();
    p
}

/// The error message of a run that must fail before its first step.
fn refused(sys: &System, opts: Options) -> String {
    match Simulation::new(sys, opts) {
        Ok(_) => panic!("the options were accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_single_fmu_is_one_instance_named_by_its_variables() {
    let sys = channel();
    assert!(sys.single_fmu);
    assert_eq!(sys.components.len(), 1);
    assert_eq!(sys.components[0].name, "Channel");
    assert!(sys.connections.is_empty());
    let r = sys.resolve("out_x").unwrap();
    assert_eq!(sys.name_of(r), "out_x");
    assert_eq!(sys.resolve("Channel.out_x").unwrap(), r);
    let e = sys.resolve("out_q").unwrap_err().to_string();
    assert!(e.contains("no variable 'out_q'"), "{e}");
    // The FMU's DefaultExperiment gives the stop time.
    assert_eq!(sys.stop_time, Some(10.0));
    let (summary, series) = run(
        &sys,
        Options {
            stop_time: Some(0.05),
            record: vec!["out_x".into(), "n_sent".into()],
            ..opts()
        },
    );
    assert_eq!(summary.steps, 5);
    assert!(series.column("out_x").is_some() && series.column("n_sent").is_some());
}

#[test]
fn an_input_file_is_interpolated_as_fmpy_does() {
    let sys = channel();
    // A ramp of in_x from 0 to 10 over 1 s, then a jump to 20 at 1 s (two rows at one time).
    let f = input_file("input_ramp", "\"time\",\"in_x\"\n0,0\n1,10\n1,20\n2,20\n");
    let (_, series) = run(
        &sys,
        Options {
            stop_time: Some(1.5),
            step_size: Some(0.25),
            input_file: Some(f),
            record: vec!["in_x".into()],
            ..opts()
        },
    );
    // The row at t holds the input of the step that ended at t, set when that step began (and at
    // the start time, the value set in Initialization Mode).
    let in_x = series.column("in_x").unwrap();
    assert_eq!(in_x, &[0.0, 0.0, 2.5, 5.0, 7.5, 20.0, 20.0]);
}

#[test]
fn bad_input_files_are_refused_with_their_line() {
    let sys = channel();
    let cases: &[(&str, &str, &str)] = &[
        ("empty", "", "empty"),
        ("no_vars", "time\n0\n", "names no variable"),
        ("unknown", "time,in_q\n0,1\n", "line 1: column 'in_q'"),
        ("output", "time,out_x\n0,1\n", "out_x is an output"),
        (
            "twice",
            "time,in_x,in_x\n0,1,2\n",
            "a second column for in_x",
        ),
        ("no_rows", "time,in_x\n", "no rows after the header"),
        (
            "cells",
            "time,in_x\n0,1\n1\n",
            "line 3: 1 values, the header names 2 columns",
        ),
        (
            "nan",
            "time,in_x\n0,NaN\n",
            "line 2: 'NaN' in column 'in_x' is not a finite number",
        ),
        ("text", "time,in_x\n0,abc\n", "'abc' in column 'in_x'"),
        (
            "back",
            "time,in_x\n1,0\n0.5,1\n",
            "line 3: time 0.5 is before the previous row's 1",
        ),
        (
            "quote",
            "\"time,in_x\n0,1\n",
            "line 1: an unterminated quoted field",
        ),
    ];
    for (name, text, expect) in cases {
        let e = refused(
            &sys,
            Options {
                stop_time: Some(1.0),
                input_file: Some(input_file(&format!("bad_input_{name}"), text)),
                ..opts()
            },
        );
        assert!(e.contains(expect), "{name}: {e}");
        assert!(
            e.contains("in.csv"),
            "{name}: the message names the file: {e}"
        );
    }
    let missing = refused(
        &sys,
        Options {
            stop_time: Some(1.0),
            input_file: Some(PathBuf::from("/nonexistent/in.csv")),
            ..opts()
        },
    );
    assert!(
        missing.contains("cannot read the input file /nonexistent/in.csv"),
        "{missing}"
    );
}

#[test]
fn an_input_file_may_not_drive_a_connected_input() {
    let sys = load_folder("input_connected", "loop.ssd");
    let e = refused(
        &sys,
        Options {
            input_file: Some(input_file("input_connected_csv", "time,b.in_x\n0,1\n")),
            ..opts()
        },
    );
    assert!(
        e.contains("b.in_x is driven by the connection from a.out_x"),
        "{e}"
    );
}

/// Memory does not grow with the step count: nothing recorded keeps no rows (it kept 8 bytes of
/// time per step), and with `keep_series` off (the CLI) the rows go only to the file.
#[test]
fn rows_are_kept_only_when_recorded_and_asked_for() {
    let sys = channel();
    let (_, series) = run(
        &sys,
        Options {
            stop_time: Some(5.0),
            ..opts()
        },
    );
    assert_eq!(series.len(), 0, "no variable recorded, no row kept");
    let csv = scratch("keep_series").join("out.csv");
    let mut sim = Simulation::new(
        &sys,
        Options {
            stop_time: Some(5.0),
            record: vec!["out_x".into()],
            output_file: Some(csv.clone()),
            keep_series: false,
            ..opts()
        },
    )
    .unwrap();
    let summary = sim.run().unwrap();
    assert_eq!(sim.series().len(), 0);
    assert_eq!(summary.rows_written, 501);
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 502);
    let (_, kept) = run(
        &sys,
        Options {
            stop_time: Some(5.0),
            record: vec!["out_x".into()],
            ..opts()
        },
    );
    assert_eq!(
        kept.len(),
        501,
        "the library keeps what it records by default"
    );
}
