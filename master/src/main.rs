//! `landing-master SYSTEM [flags]`: the command line over the `landing_master` library.

#![deny(unsafe_code)]

use std::path::PathBuf;
use std::process::ExitCode;

use landing_master::{Algorithm, Error, ErrorKind, Options, Simulation, System};

const HELP: &str = "\
landing-master: fixed-step co-simulation of an SSP 1.0 system of FMI 2.0 Co-Simulation FMUs

USAGE:
    landing-master SYSTEM [FLAGS]

SYSTEM is a .ssp archive (SystemStructure.ssd at its root, FMUs under resources/), a folder
containing SystemStructure.ssd, or an .ssd file (its sources are relative to its folder).

FLAGS:
    --start-time T          start time, s (default: SSD DefaultExperiment startTime, else 0)
    --stop-time T           stop time, s (default: SSD DefaultExperiment stopTime)
    --step-size H           communication step, s (default: the SSD's osp:FixedStepAlgorithm
                            baseStepSize, else the smallest FMU DefaultExperiment stepSize,
                            else 0.01)
    --algorithm A           gauss-seidel (default) or jacobi (every connection lagged one step,
                            like libcosim and FMPy)
    --order a,b,c           Gauss-Seidel stepping order, every instance once. Default: the SSD's
                            stepping-order annotation (org.uav-ugv-landing.stepping-order), else
                            derived from the connections. The summary says which order ran
    --ssv FILE              apply a parameter set (.ssv, names instance.variable) after the SSD's
                            parameter bindings; repeatable, later files win
    --set INST.VAR=VALUE    set a start value, applied last; repeatable. Real, Integer,
                            Boolean (true/false/1/0) or String, as the model description says
    --stop-when COND        stop after the step at which COND holds: INST.FLAG (a Boolean is
                            true) or INST.VAR OP VALUE with OP one of > < >= <= == !=;
                            repeatable, any one stops the run
    --scenario FILE         timed events, libcosim JSON scenario format:
                            {\"events\":[{\"time\":30,\"model\":\"tdpa_a\",\"variable\":\"tdpa_on\",
                              \"action\":\"override\",\"value\":true}]}
                            actions: override, bias, reset
    --output-file FILE      write results as CSV (time, then instance.variable columns); the row
                            at time t holds the values after the step that ends at t
    --record INST.VAR       record this variable (INST.* for every output of INST); repeatable.
                            Default with --output-file: every output of every instance
    --record-all-outputs    record every output of every instance
    --decimation N          write every Nth step (plus the first and the last row); default 1
    --summary-json FILE     write the summary (or the error) as JSON
    -v, --verbose           print the stepping order, lagged connections, start values,
                            scenario events and the FMUs' log lines to stderr
    -h, --help              this text
    --version               the version

EXIT STATUS: 0 when the run completed (stop time or stop condition), 1 on an error of the system
or an FMU, 2 on a usage error.

EXAMPLE:
    landing-master fmus/Landing.ssp --stop-time 120 --stop-when ugv.landed --stop-when ugv.crashed \\
        --output-file landing.csv --decimation 10 --summary-json summary.json
";

struct Cli {
    system: PathBuf,
    options: Options,
    summary_json: Option<PathBuf>,
}

fn parse_f64(flag: &str, v: &str) -> Result<f64, Error> {
    v.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| Error::usage(format!("{flag}: '{v}' is not a number")))
}

/// `Ok(None)` for --help / --version (already printed).
fn parse_args(args: Vec<String>) -> Result<Option<Cli>, Error> {
    let mut o = Options::default();
    let mut system = None;
    let mut summary_json = None;
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (arg.clone(), None),
        };
        let takes_value = matches!(
            flag.as_str(),
            "--start-time"
                | "--stop-time"
                | "--step-size"
                | "--algorithm"
                | "--order"
                | "--ssv"
                | "--set"
                | "--stop-when"
                | "--scenario"
                | "--output-file"
                | "--record"
                | "--decimation"
                | "--summary-json"
        );
        let value = if takes_value {
            match inline {
                Some(v) => v,
                None => it
                    .next()
                    .ok_or_else(|| Error::usage(format!("{flag} needs a value")))?,
            }
        } else {
            if inline.is_some() {
                return Err(Error::usage(format!("{flag} takes no value")));
            }
            String::new()
        };
        match flag.as_str() {
            "-h" | "--help" => {
                print!("{HELP}");
                return Ok(None);
            }
            "--version" => {
                println!("landing-master {}", env!("CARGO_PKG_VERSION"));
                return Ok(None);
            }
            "--start-time" => o.start_time = Some(parse_f64(&flag, &value)?),
            "--stop-time" => o.stop_time = Some(parse_f64(&flag, &value)?),
            "--step-size" => o.step_size = Some(parse_f64(&flag, &value)?),
            "--algorithm" => o.algorithm = Algorithm::parse(&value)?,
            "--order" => o.order = Some(value.split(',').map(|s| s.trim().to_string()).collect()),
            "--ssv" => o.ssv_files.push(PathBuf::from(value)),
            "--set" => o.sets.push(value),
            "--stop-when" => o.stop_when.push(value),
            "--scenario" => o.scenario = Some(PathBuf::from(value)),
            "--output-file" => o.output_file = Some(PathBuf::from(value)),
            "--record" => o.record.push(value),
            "--record-all-outputs" => o.record_all_outputs = true,
            "--decimation" => {
                o.decimation = value
                    .trim()
                    .parse::<u64>()
                    .ok()
                    .filter(|n| *n >= 1)
                    .ok_or_else(|| {
                        Error::usage(format!("--decimation: '{value}' is not an integer >= 1"))
                    })?
            }
            "--summary-json" => summary_json = Some(PathBuf::from(value)),
            "-v" | "--verbose" => o.verbose = true,
            f if f.starts_with('-') && f.len() > 1 => {
                return Err(Error::usage(format!(
                    "unknown flag '{f}' (see landing-master --help)"
                )));
            }
            _ => {
                if system.is_some() {
                    return Err(Error::usage(format!(
                        "a second SYSTEM argument '{arg}' (give one .ssp, folder or .ssd)"
                    )));
                }
                system = Some(PathBuf::from(arg));
            }
        }
    }
    let system = system.ok_or_else(|| {
        Error::usage("no SYSTEM given (usage: landing-master SYSTEM [FLAGS]; see --help)")
    })?;
    if o.output_file.is_some() && o.record.is_empty() {
        o.record_all_outputs = true;
    }
    Ok(Some(Cli {
        system,
        options: o,
        summary_json,
    }))
}

fn write_json(path: &PathBuf, v: &serde_json::Value) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(v).unwrap_or_default() + "\n";
    std::fs::write(path, text)
        .map_err(|e| Error::io(format!("cannot write {}", path.display()), &e))
}

fn run(cli: &Cli) -> Result<(), Error> {
    let system = System::load(&cli.system)?;
    for w in &system.warnings {
        eprintln!("landing-master: warning: {w}");
    }
    let mut sim = Simulation::new(&system, cli.options.clone())?;
    landing_master::landing::attach(&mut sim);
    if !cli.options.verbose {
        for w in &sim.warnings {
            eprintln!("landing-master: warning: {w}");
        }
    }
    let summary = match sim.run() {
        Ok(s) => s,
        Err(mut e) => {
            if let Some(p) = &cli.options.output_file
                && sim.rows_written() > 0
            {
                e.message.push_str(&format!(
                    " (the {} rows recorded up to the error are in {})",
                    sim.rows_written(),
                    p.display()
                ));
            }
            return Err(e);
        }
    };
    print!("{summary}");
    if let Some(p) = &cli.summary_json {
        write_json(p, &summary.to_json())?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = match parse_args(std::env::args().skip(1).collect()) {
        Ok(Some(cli)) => cli,
        Ok(None) => return ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("landing-master: error: {e}");
            return ExitCode::from(2);
        }
    };
    // Capture the FMUs' log lines: they go into the error messages, and with --verbose to stderr.
    landing_master::fmu_log::install(cli.options.verbose);
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("landing-master: error: {e}");
            if let Some(p) = &cli.summary_json {
                let v = serde_json::json!({
                    "system": cli.system.display().to_string(),
                    "error": e.message,
                    "error_kind": format!("{:?}", e.kind),
                });
                if let Err(w) = write_json(p, &v) {
                    eprintln!("landing-master: error: {w}");
                }
            }
            ExitCode::from(if e.kind == ErrorKind::Usage { 2 } else { 1 })
        }
    }
}
