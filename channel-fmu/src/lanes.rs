//! The packet's lanes: what one radio packet of the landing carries (`docs/tdpa-design.md`,
//! section 2 and pitfall c).
//!
//! Every lane exists twice in the FMU: `in_<s>` (the sender's value) and `out_<s>` (the value of the
//! packet the receiver holds). The names are a contract for system files; keep them regular.

/// Number of Real lanes in a packet.
pub const N_LANES: usize = 16;

/// One lane: its suffix, both FMU variable names, unit and descriptions.
#[derive(Debug, Clone, Copy)]
pub struct Lane {
    pub suffix: &'static str,
    pub input: &'static str,
    pub output: &'static str,
    pub unit: &'static str,
    pub in_description: &'static str,
    pub out_description: &'static str,
}

macro_rules! lane {
    ($s:literal, $unit:literal, $what:literal) => {
        Lane {
            suffix: $s,
            input: concat!("in_", $s),
            output: concat!("out_", $s),
            unit: $unit,
            in_description: concat!("Sender side: ", $what, " (sampled into each packet)"),
            out_description: concat!("Receiver side: ", $what, " of the held packet"),
        }
    };
}

/// The lanes in packet order. Position and velocity feed the extrapolation of paper eqs. 20 and 21,
/// `V` the delayed ground speed of eqs. 18 and 19, `f` and `e_in` the TDPA effort and the cumulative
/// input energy that must cross the channel (eqs. 8, 9, 12, 13; `docs/tdpa-design.md` pitfall c), `epoch`
/// the coordinated energy-account reset counter (`docs/tdpa-reduced-study.md`, finding 6), `f_lat` the
/// lateral effort of the 2-D port (finding 5); `aux1`, `aux2` the 2-D port's effort vector (the
/// TDPA's `fx_sent`, `fy_sent`: the vector its vehicle applied over the previous step, N); `aux3..aux5` are spare (e.g. an effort slope, finding 3).
pub const LANES: [Lane; N_LANES] = [
    lane!("x", "m", "position x"),
    lane!("y", "m", "position y"),
    lane!("h", "m", "altitude h"),
    lane!("vx", "m/s", "velocity x"),
    lane!("vy", "m/s", "velocity y"),
    lane!("vz", "m/s", "velocity z"),
    lane!("V", "m/s", "ground speed V_k"),
    lane!("f", "N", "TDPA effort f"),
    lane!("e_in", "J", "TDPA cumulative input energy E_in"),
    lane!("epoch", "1", "energy-account epoch counter"),
    lane!("f_lat", "N", "lateral TDPA effort"),
    lane!("aux1", "N", "2-D TDPA effort x"),
    lane!("aux2", "N", "2-D TDPA effort y"),
    lane!("aux3", "1", "spare lane 3"),
    lane!("aux4", "1", "spare lane 4"),
    lane!("aux5", "1", "spare lane 5"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_regular_and_unique() {
        let mut seen = std::collections::HashSet::new();
        for l in LANES {
            assert_eq!(l.input, format!("in_{}", l.suffix));
            assert_eq!(l.output, format!("out_{}", l.suffix));
            assert!(seen.insert(l.suffix), "duplicate lane {}", l.suffix);
        }
        assert_eq!(seen.len(), N_LANES);
    }
}
