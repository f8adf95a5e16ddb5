//! `landing-master [run] SYSTEM [flags]` and `landing-master inspect SYSTEM`: the command line over
//! the `landing_master` library. The flags are declared with clap (derive), and the help text is
//! generated from these declarations.

#![deny(unsafe_code)]

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

use clap::error::{ContextKind, ContextValue, ErrorKind as ClapErrorKind};
use clap::{ArgAction, Args, Parser, Subcommand};
use landing_master::summary::fmt_g;
use landing_master::{Algorithm, Error, ErrorKind, Options, Simulation, System};

/// A line on stderr; a closed stderr is ignored (`eprintln!` panics on it, with a backtrace).
macro_rules! say {
    ($($t:tt)*) => {{
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

/// Exit status of a run stopped by `--timeout`.
const EXIT_TIMEOUT: u8 = 3;
/// Exit status of a run ended by SIGINT, SIGTERM or SIGHUP (128 + SIGINT, the shells' convention).
const EXIT_SIGNAL: u8 = 130;

/// Catch SIGINT, SIGTERM and SIGHUP: the first one sets the returned counter, which the step loop
/// reads between steps to end the run cleanly (FMUs freed, their extracted folders removed, the
/// rows so far written); a second one exits at once (a step that does not return).
fn catch_signals() -> Arc<AtomicU32> {
    let count = Arc::new(AtomicU32::new(0));
    let c = Arc::clone(&count);
    // A failure (another handler already installed, as in a test harness) leaves the default.
    let _ = ctrlc::set_handler(move || {
        if c.fetch_add(1, Ordering::SeqCst) >= 1 {
            std::process::exit(i32::from(EXIT_SIGNAL));
        }
    });
    count
}

/// How the step loop ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ending {
    /// Stop time, stop condition, or an FMU that ended the simulation.
    Completed,
    /// `--timeout`.
    Timeout,
    /// SIGINT, SIGTERM or SIGHUP.
    Signal,
}

const AFTER_HELP: &str = "\
SYSTEM is a .ssp archive (SystemStructure.ssd at its root, FMUs under resources/), a folder
containing SystemStructure.ssd, or an .ssd file (its sources are relative to its folder). It can
also be a single .fmu: one instance whose variables are named without the instance prefix (as
FMPy names them), with the FMU's DefaultExperiment, inputs driven by --input-file.

EXIT STATUS: 0 when the run completed (stop time, stop condition, or an FMU that ended the
simulation with fmi2Discard and fmi2Terminated), 1 on an error of the system
or an FMU, 2 on a usage error, 3 when --timeout stopped the run (the rows recorded so far are in
the CSV, the summary is printed and written), 130 when SIGINT (Ctrl-C), SIGTERM or SIGHUP stopped
it between two steps (the same, and the extracted FMUs are removed; a second signal exits at once).

EXAMPLES:
    landing-master fmus/Landing.ssp --stop-time 120 --stop-when ugv.landed --stop-when ugv.crashed \\
        --output-file landing.csv --decimation 10 --summary-json summary.json
    landing-master inspect fmus/Landing.ssp
    landing-master fmus/Ugv.fmu --stop-time 45 --step-size 0.05 --output-file ugv_alone.csv \\
        --input-file cross-check/fmus/2.0/cs/linux64/uav-ugv-landing/0.1.0/Ugv/Ugv_in.csv
";

/// landing-master: fixed-step co-simulation of an SSP 1.0 system of FMI 2.0 Co-Simulation FMUs
#[derive(Parser, Debug)]
#[command(
    name = "landing-master",
    version,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    disable_help_subcommand = true,
    disable_help_flag = true,
    args_override_self = true,
    after_long_help = AFTER_HELP,
    after_help = AFTER_HELP,
    override_usage = "landing-master SYSTEM [FLAGS]\n       landing-master run SYSTEM [FLAGS]\n       landing-master inspect SYSTEM"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run SYSTEM (the same as without a subcommand)
    #[command(disable_help_flag = true, args_override_self = true, after_long_help = AFTER_HELP)]
    Run(Box<RunArgs>),
    /// Print the instances, connectors, parameters, connections and the stepping order of SYSTEM
    #[command(disable_help_flag = true)]
    Inspect(InspectArgs),
}

#[derive(Args, Debug)]
struct InspectArgs {
    /// The system: a .ssp archive, a folder containing SystemStructure.ssd, an .ssd file, or a
    /// single .fmu
    #[arg(value_name = "SYSTEM")]
    system: Option<PathBuf>,
    /// This text
    #[arg(short, long, action = ArgAction::HelpLong)]
    help: Option<bool>,
}

#[derive(Args, Debug)]
struct RunArgs {
    /// The system: a .ssp archive, a folder containing SystemStructure.ssd, an .ssd file, or a
    /// single .fmu
    #[arg(value_name = "SYSTEM")]
    system: Option<PathBuf>,
    /// Start time, s (default: SSD DefaultExperiment startTime, else 0)
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    start_time: Option<String>,
    /// Stop time, s (default: SSD DefaultExperiment stopTime)
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    stop_time: Option<String>,
    /// Communication step, s (default: the SSD's osp:FixedStepAlgorithm baseStepSize, else the
    /// smallest FMU DefaultExperiment stepSize, else 0.01)
    #[arg(long, value_name = "H", allow_hyphen_values = true)]
    step_size: Option<String>,
    /// gauss-seidel (default) or jacobi (every connection lagged one step, like libcosim and
    /// FMPy)
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    algorithm: Option<String>,
    /// Gauss-Seidel stepping order, every instance once. Default: the SSD's stepping-order
    /// annotation (org.uav-ugv-landing.stepping-order), else derived from the connections. The
    /// summary says which order ran
    #[arg(long, value_name = "a,b,c", allow_hyphen_values = true)]
    order: Option<String>,
    /// Apply a parameter set (.ssv, names instance.variable) after the SSD's parameter bindings;
    /// repeatable, later files win
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    ssv: Vec<PathBuf>,
    /// Set a start value, applied last; repeatable. Real, Integer, Boolean (true/false/1/0) or
    /// String, as the model description says
    #[arg(long, value_name = "INST.VAR=VALUE", allow_hyphen_values = true)]
    set: Vec<String>,
    /// Stop after the step at which COND holds: INST.FLAG (a Boolean is true) or INST.VAR OP
    /// VALUE with OP one of > < >= <= == !=; repeatable, any one stops the run
    #[arg(long, value_name = "COND", allow_hyphen_values = true)]
    stop_when: Vec<String>,
    /// Timed events, libcosim JSON scenario format:
    /// {"events":[{"time":30,"model":"tdpa_a","variable":"tdpa_on","action":"override","value":true}]};
    /// actions: override, bias, reset
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    scenario: Option<PathBuf>,
    /// Drive unconnected inputs from a CSV table (time, then one column per variable, as the FMI
    /// Cross-Check's <Model>_in.csv): continuous Reals interpolated linearly, other variables
    /// holding the last row at or before t, as FMPy does
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    input_file: Option<PathBuf>,
    /// Write results as CSV (time, then instance.variable columns); the row at time t holds the
    /// values after the step that ends at t
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    output_file: Option<PathBuf>,
    /// Record this variable (INST.* for every output of INST); repeatable. Default with
    /// --output-file: every output of every instance
    #[arg(long, value_name = "INST.VAR", allow_hyphen_values = true)]
    record: Vec<String>,
    /// Record every output of every instance
    #[arg(long)]
    record_all_outputs: bool,
    /// Write every Nth step (plus the first and the last row); default 1
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    decimation: Option<String>,
    /// Write the summary (or the error) as JSON
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    summary_json: Option<PathBuf>,
    /// Time every FMI call of the steps (fmi2DoStep per instance, the connections' gets and sets,
    /// the observers' reads) and add the sums to the summary (fmi_profile in the JSON); off by
    /// default because reading the clock around each call costs time of its own
    #[arg(long)]
    profile: bool,
    /// Wall-clock limit of the run, s: when it is reached (checked after every step), the run
    /// stops after that step, the rows recorded so far are written, the summary is printed and
    /// written, and landing-master exits with status 3
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    timeout: Option<String>,
    /// A progress line on stderr (simulated time / stop time, rate, ETA) for a run longer than
    /// a second, updated at most 4 times a second. Default: when stderr is a terminal
    #[arg(long, overrides_with = "no_progress")]
    progress: bool,
    /// No progress line
    #[arg(long, overrides_with = "progress")]
    no_progress: bool,
    /// What is printed to stderr: error (errors only), warning (default: and the master's
    /// warnings), info (and the stepping order, lagged connections, start values, scenario
    /// events and the FMUs' log lines of status OK, Warning, Error and Fatal), debug (and the
    /// FMUs' fmi2Discard lines)
    #[arg(long, value_name = "LEVEL", value_parser = ["error", "warning", "info", "debug"])]
    log_level: Option<String>,
    /// The same as --log-level debug (when --log-level is not given)
    #[arg(short, long)]
    verbose: bool,
    /// This text
    #[arg(short, long, action = ArgAction::HelpLong)]
    help: Option<bool>,
}

/// `--log-level`, least to most verbose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum LogLevel {
    Error,
    Warning,
    Info,
    Debug,
}

impl LogLevel {
    /// The FMU log lines echoed at this level (the `fmi` crate maps fmi2Discard to Trace).
    fn fmu_echo(self) -> log::LevelFilter {
        match self {
            LogLevel::Error | LogLevel::Warning => log::LevelFilter::Off,
            LogLevel::Info => log::LevelFilter::Info,
            LogLevel::Debug => log::LevelFilter::Trace,
        }
    }
}

/// A resolved run.
struct RunCli {
    system: PathBuf,
    options: Options,
    summary_json: Option<PathBuf>,
    timeout: Option<Duration>,
    progress: bool,
    log_level: LogLevel,
}

enum Parsed {
    /// --help / --version, already printed.
    Done,
    Run(Box<RunCli>),
    Inspect(PathBuf),
}

fn parse_f64(flag: &str, v: &str) -> Result<f64, Error> {
    v.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| Error::usage(format!("{flag}: '{v}' is not a number")))
}

fn context(e: &clap::Error, k: ContextKind) -> Option<String> {
    match e.get(k)? {
        ContextValue::String(s) => Some(s.clone()),
        ContextValue::Strings(v) => Some(v.join(", ")),
        other => Some(other.to_string()),
    }
}

/// A clap error as the one-line usage error it stands for.
fn usage_error(e: &clap::Error) -> Error {
    // "--stop-time <T>" -> "--stop-time".
    let flag = context(e, ContextKind::InvalidArg)
        .map(|a| a.split([' ', '=']).next().unwrap_or_default().to_string());
    let msg = match (e.kind(), flag) {
        (ClapErrorKind::UnknownArgument, Some(a)) if a.starts_with('-') => {
            format!("unknown flag '{a}' (see landing-master --help)")
        }
        (ClapErrorKind::UnknownArgument, Some(a)) => {
            format!("a second SYSTEM argument '{a}' (give one .ssp, folder or .ssd)")
        }
        // `SYSTEM SYSTEM2`: clap takes the second word for a subcommand.
        (ClapErrorKind::ArgumentConflict, _)
            if context(e, ContextKind::InvalidSubcommand).is_some() =>
        {
            format!(
                "a second SYSTEM argument '{}' (give one .ssp, folder or .ssd)",
                context(e, ContextKind::InvalidSubcommand).unwrap_or_default()
            )
        }
        (ClapErrorKind::InvalidValue, Some(f)) => match context(e, ContextKind::InvalidValue) {
            Some(v) if !v.is_empty() => format!(
                "{f}: unknown value '{v}' (known: {})",
                context(e, ContextKind::ValidValue).unwrap_or_default()
            ),
            _ => format!("{f} needs a value"),
        },
        (ClapErrorKind::TooManyValues, Some(f)) => {
            format!("{f} takes no value")
        }
        _ => {
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or("bad arguments").trim();
            format!(
                "{} (see landing-master --help)",
                line.strip_prefix("error: ").unwrap_or(line)
            )
        }
    };
    Error::usage(msg)
}

fn resolve_run(a: RunArgs) -> Result<RunCli, Error> {
    let system = a.system.ok_or_else(|| {
        Error::usage("no SYSTEM given (usage: landing-master SYSTEM [FLAGS]; see --help)")
    })?;
    let num = |flag: &str, v: &Option<String>| v.as_ref().map(|v| parse_f64(flag, v)).transpose();
    let mut o = Options {
        start_time: num("--start-time", &a.start_time)?,
        stop_time: num("--stop-time", &a.stop_time)?,
        step_size: num("--step-size", &a.step_size)?,
        ..Options::default()
    };
    if let Some(alg) = &a.algorithm {
        o.algorithm = Algorithm::parse(alg)?;
    }
    o.order = a
        .order
        .map(|v| v.split(',').map(|s| s.trim().to_string()).collect());
    o.ssv_files = a.ssv;
    o.sets = a.set;
    o.stop_when = a.stop_when;
    o.scenario = a.scenario;
    o.input_file = a.input_file;
    // The CLI writes rows to the output file and never reads them back.
    o.keep_series = false;
    o.output_file = a.output_file;
    o.record = a.record;
    o.record_all_outputs = a.record_all_outputs;
    if let Some(value) = &a.decimation {
        o.decimation = value
            .trim()
            .parse::<u64>()
            .ok()
            .filter(|n| *n >= 1)
            .ok_or_else(|| {
                Error::usage(format!("--decimation: '{value}' is not an integer >= 1"))
            })?;
    }
    if o.output_file.is_some() && o.record.is_empty() {
        o.record_all_outputs = true;
    }
    let timeout = match &a.timeout {
        None => None,
        Some(v) => {
            let s = parse_f64("--timeout", v)?;
            if s <= 0.0 {
                return Err(Error::usage(format!(
                    "--timeout: '{v}' is not a positive number of seconds"
                )));
            }
            Some(Duration::from_secs_f64(s))
        }
    };
    let log_level = match a.log_level.as_deref() {
        Some("error") => LogLevel::Error,
        Some("warning") => LogLevel::Warning,
        Some("info") => LogLevel::Info,
        Some("debug") => LogLevel::Debug,
        Some(other) => {
            return Err(Error::usage(format!(
                "--log-level: unknown level '{other}'"
            )));
        }
        None if a.verbose => LogLevel::Debug,
        None => LogLevel::Warning,
    };
    o.verbose = log_level >= LogLevel::Info;
    o.profile = a.profile;
    let progress = if a.progress {
        true
    } else if a.no_progress {
        false
    } else {
        std::io::stderr().is_terminal()
    };
    Ok(RunCli {
        system,
        options: o,
        summary_json: a.summary_json,
        timeout,
        progress,
        log_level,
    })
}

fn parse_args(args: Vec<String>) -> Result<Parsed, Error> {
    let argv = std::iter::once("landing-master".to_string()).chain(args);
    let cli = match Cli::try_parse_from(argv) {
        Ok(c) => c,
        Err(e) => {
            return match e.kind() {
                ClapErrorKind::DisplayHelp | ClapErrorKind::DisplayVersion => {
                    let _ = e.print();
                    Ok(Parsed::Done)
                }
                _ => Err(usage_error(&e)),
            };
        }
    };
    match cli.command {
        None => Ok(Parsed::Run(Box::new(resolve_run(cli.run)?))),
        Some(Command::Run(a)) => Ok(Parsed::Run(Box::new(resolve_run(*a)?))),
        Some(Command::Inspect(a)) => a.system.map(Parsed::Inspect).ok_or_else(|| {
            Error::usage("no SYSTEM given (usage: landing-master inspect SYSTEM; see --help)")
        }),
    }
}

fn write_json(path: &PathBuf, v: &serde_json::Value) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(v).unwrap_or_default() + "\n";
    std::fs::write(path, text)
        .map_err(|e| Error::io(format!("cannot write {}", path.display()), &e))
}

/// The progress line on stderr: shown once the run has taken a second, redrawn at most 4 times a
/// second; on a terminal one line rewritten in place, else one line per update.
struct Progress {
    enabled: bool,
    tty: bool,
    start: Instant,
    last: Option<Instant>,
    shown: bool,
}

impl Progress {
    const DELAY: Duration = Duration::from_secs(1);
    const PERIOD: Duration = Duration::from_millis(250);

    fn new(enabled: bool, start: Instant) -> Progress {
        Progress {
            enabled,
            tty: std::io::stderr().is_terminal(),
            start,
            last: None,
            shown: false,
        }
    }

    fn update(&mut self, sim: &Simulation) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        let wall = now - self.start;
        if wall < Self::DELAY || self.last.is_some_and(|l| now - l < Self::PERIOD) {
            return;
        }
        self.last = Some(now);
        let (t0, t1, t) = (sim.start_time(), sim.stop_time(), sim.time());
        let rate = (t - t0) / wall.as_secs_f64();
        let eta = if rate > 0.0 {
            format!("{:.0} s", (t1 - t) / rate)
        } else {
            "?".to_string()
        };
        let line = format!(
            "landing-master: t = {} / {} s ({:.0}%), {}x real time, ETA {eta}",
            fmt_g(t),
            fmt_g(t1),
            if t1 > t0 {
                100.0 * (t - t0) / (t1 - t0)
            } else {
                100.0
            },
            fmt_g(rate),
        );
        let mut err = std::io::stderr().lock();
        let _ = if self.tty {
            write!(err, "\r{line}\x1b[K")
        } else {
            writeln!(err, "{line}")
        };
        let _ = err.flush();
        self.shown = true;
    }

    /// End the line in place (a terminal) before anything else is printed.
    fn finish(&mut self) {
        if self.shown && self.tty {
            say!();
        }
        self.shown = false;
    }
}

/// Initialize and step to the end, or until the wall-clock limit or a signal.
fn step_all(
    sim: &mut Simulation,
    cli: &RunCli,
    start: Instant,
    signals: &AtomicU32,
) -> Result<Ending, Error> {
    let mut progress = Progress::new(cli.progress, start);
    let over = |limit: Option<Duration>| limit.is_some_and(|l| start.elapsed() >= l);
    let r = (|| {
        sim.initialize()?;
        loop {
            if signals.load(Ordering::SeqCst) > 0 {
                sim.stop_early("a signal (SIGINT, SIGTERM or SIGHUP)")?;
                return Ok(Ending::Signal);
            }
            if over(cli.timeout) {
                let l = cli.timeout.unwrap_or_default().as_secs_f64();
                sim.stop_early(&format!("the wall-clock limit --timeout {} s", fmt_g(l)))?;
                return Ok(Ending::Timeout);
            }
            if !sim.step()? {
                return Ok(Ending::Completed);
            }
            progress.update(sim);
        }
    })();
    progress.finish();
    r
}

fn run(cli: &RunCli) -> Result<ExitCode, Error> {
    let start = Instant::now();
    let signals = catch_signals();
    let warn = cli.log_level >= LogLevel::Warning;
    let system = System::load(&cli.system)?;
    if warn {
        for w in &system.warnings {
            say!("landing-master: warning: {w}");
        }
    }
    let mut sim = Simulation::new(&system, cli.options.clone())?;
    landing_master::landing::attach(&mut sim);
    // With info and debug the engine prints its warnings with the plan.
    if warn && !cli.options.verbose {
        for w in &sim.warnings {
            say!("landing-master: warning: {w}");
        }
    }
    let stepped = step_all(&mut sim, cli, start, &signals);
    let ending = match stepped {
        Ok(t) => t,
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
    let summary = sim.finish()?;
    // A closed stdout (`| head -1`) is not an error: what was asked for is printed as far as it goes.
    let _ = write!(std::io::stdout(), "{summary}");
    let _ = std::io::stdout().flush();
    if let Some(p) = &cli.summary_json {
        write_json(p, &summary.to_json())?;
    }
    let kept = match &cli.options.output_file {
        Some(p) => format!(
            "; the {} rows recorded are in {}",
            sim.rows_written(),
            p.display()
        ),
        None => String::new(),
    };
    if ending == Ending::Signal {
        say!(
            "landing-master: interrupted by a signal at t = {} s (step {} of {}); the run stopped \
             there{kept}",
            fmt_g(sim.time()),
            sim.steps_taken(),
            sim.num_steps()
        );
        return Ok(ExitCode::from(EXIT_SIGNAL));
    }
    if ending == Ending::Timeout {
        say!(
            "landing-master: error: the wall-clock limit --timeout {} s was reached at t = {} s \
             (step {} of {}); the run stopped there{kept}",
            fmt_g(cli.timeout.unwrap_or_default().as_secs_f64()),
            fmt_g(sim.time()),
            sim.steps_taken(),
            sim.num_steps()
        );
        return Ok(ExitCode::from(EXIT_TIMEOUT));
    }
    Ok(ExitCode::SUCCESS)
}

/// `landing-master inspect SYSTEM`.
fn inspect(path: &PathBuf) -> Result<(), Error> {
    let sys = System::load(path)?;
    let mut out = String::new();
    inspect_text(&sys, &mut out);
    // A closed pipe (`| head`) is not an error.
    let _ = std::io::stdout().write_all(out.as_bytes());
    for w in &sys.warnings {
        say!("landing-master: warning: {w}");
    }
    Ok(())
}

fn inspect_text(sys: &System, out: &mut String) {
    use landing_master::system::Causality;
    use std::fmt::Write as _;
    let w = out;
    let _ = writeln!(w, "system '{}' ({})", sys.name, sys.ssd_label);
    let opt = |x: Option<f64>| x.map(fmt_g).unwrap_or_else(|| "-".to_string());
    let _ = writeln!(
        w,
        "default experiment: start {} s, stop {} s, base step {} s",
        opt(sys.start_time),
        opt(sys.stop_time),
        opt(sys.base_step_size)
    );
    let _ = writeln!(w, "\ninstances ({}):", sys.components.len());
    for c in &sys.components {
        let m = &sys.models[c.model];
        let _ = writeln!(
            w,
            "  {:<10} {}  model {}  guid {}",
            c.name, m.source, m.model_name, m.guid
        );
    }
    for (ci, c) in sys.components.iter().enumerate() {
        let m = sys.model_of(ci);
        let _ = writeln!(w, "\nconnectors of {} (causality, type, unit):", c.name);
        for v in &m.vars {
            if matches!(v.causality, Causality::Input | Causality::Output) {
                let _ = writeln!(
                    w,
                    "  {:<8} {:<8} {:<24} {}",
                    format!("{:?}", v.causality).to_lowercase(),
                    format!("{:?}", v.ty),
                    v.name,
                    if v.unit.is_empty() { "-" } else { &v.unit }
                );
            }
        }
        let _ = writeln!(
            w,
            "parameters of {} (model description start; SSD value):",
            c.name
        );
        for (vi, v) in m.vars.iter().enumerate() {
            if v.causality != Causality::Parameter {
                continue;
            }
            let r = landing_master::system::VarRef { comp: ci, var: vi };
            let bound = sys.parameters.iter().rev().find(|a| a.target == r);
            let unit = if v.unit.is_empty() || v.unit == "1" {
                String::new()
            } else {
                format!(" {}", v.unit)
            };
            let _ = writeln!(
                w,
                "  {:<24} {}{unit}{}",
                v.name,
                v.start.as_deref().unwrap_or("-"),
                match bound {
                    Some(a) => format!("; {} ({})", a.value, a.origin),
                    None => String::new(),
                }
            );
        }
    }
    let _ = writeln!(w, "\nconnections ({}):", sys.connections.len());
    for c in &sys.connections {
        let lin = match c.linear {
            Some((f, o)) => format!("  (factor {}, offset {})", fmt_g(f), fmt_g(o)),
            None => String::new(),
        };
        let _ = writeln!(w, "  {} -> {}{lin}", sys.name_of(c.from), sys.name_of(c.to));
    }
    let names = |idx: &[usize]| {
        idx.iter()
            .map(|&i| sys.components[i].name.as_str())
            .collect::<Vec<_>>()
            .join(" -> ")
    };
    let edges: Vec<(usize, usize)> = sys
        .connections
        .iter()
        .map(|c| (c.from.comp, c.to.comp))
        .collect();
    let derived = landing_master::order::gauss_seidel(sys.components.len(), &edges);
    let _ = writeln!(w, "\nstepping order (Gauss-Seidel):");
    match &sys.stepping_order {
        Some(idx) => {
            let _ = writeln!(
                w,
                "  default  {} (the SSD's stepping-order annotation, {})",
                names(idx),
                landing_master::ssp::STEPPING_ORDER_ANNOTATION
            );
        }
        None => {
            let _ = writeln!(
                w,
                "  default  {} (derived from the connections; the SSD has no stepping-order annotation)",
                names(&derived.order)
            );
        }
    }
    let _ = writeln!(
        w,
        "  derived from the connections: {}",
        names(&derived.order)
    );
}

fn main() -> ExitCode {
    let parsed = match parse_args(std::env::args().skip(1).collect()) {
        Ok(p) => p,
        Err(e) => {
            say!("landing-master: error: {e}");
            return ExitCode::from(2);
        }
    };
    let cli = match parsed {
        Parsed::Done => return ExitCode::SUCCESS,
        Parsed::Inspect(p) => {
            return match inspect(&p) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    say!("landing-master: error: {e}");
                    ExitCode::from(if e.kind == ErrorKind::Usage { 2 } else { 1 })
                }
            };
        }
        Parsed::Run(cli) => cli,
    };
    // Capture the FMUs' log lines: they go into the error messages, and from --log-level info up
    // to stderr.
    landing_master::fmu_log::install_with_echo(cli.log_level.fmu_echo());
    match run(&cli) {
        Ok(code) => code,
        Err(e) => {
            say!("landing-master: error: {e}");
            if let Some(p) = &cli.summary_json {
                let v = serde_json::json!({
                    "system": cli.system.display().to_string(),
                    "error": e.message,
                    "error_kind": format!("{:?}", e.kind),
                });
                if let Err(w) = write_json(p, &v) {
                    say!("landing-master: error: {w}");
                }
            }
            ExitCode::from(if e.kind == ErrorKind::Usage { 2 } else { 1 })
        }
    }
}
