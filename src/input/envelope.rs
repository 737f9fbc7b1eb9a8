//! The physical envelope of every input: a hard range outside which the value is impossible
//! (an error) and a plausible range outside which it is legal but unusual (a warning), with
//! the source of each. Written once, here, as data beside the schema; the study-file
//! reference in the book is generated from this table (`stickslip reference`), and a test
//! keeps the two equal.
//!
//! Bounds are written in the unit of the row (`unit`), converted to SI when checked. Field
//! paths use `*` for a list index (`string.*.od`).

use crate::units::{KG_M3_PER_PPG, M3_PER_GAL, M_PER_FT, M_PER_IN, NM_PER_FTLBF, PA_PER_PSI};

/// One end of a range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// the value itself is allowed
    Closed(f64),
    /// only values strictly inside
    Open(f64),
    /// no limit on this side
    Unbounded,
}

impl Bound {
    /// Is `v` on the allowed side of this bound as a lower bound?
    pub fn below_ok(self, v: f64) -> bool {
        match self {
            Bound::Closed(b) => v >= b,
            Bound::Open(b) => v > b,
            Bound::Unbounded => true,
        }
    }
    /// … as an upper bound?
    pub fn above_ok(self, v: f64) -> bool {
        match self {
            Bound::Closed(b) => v <= b,
            Bound::Open(b) => v < b,
            Bound::Unbounded => true,
        }
    }
    fn scaled(self, k: f64) -> Bound {
        match self {
            Bound::Closed(b) => Bound::Closed(b * k),
            Bound::Open(b) => Bound::Open(b * k),
            Bound::Unbounded => Bound::Unbounded,
        }
    }
}

/// A display unit: its label and how many SI units one of it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub label: &'static str,
    pub si: f64,
}

const fn unit(label: &'static str, si: f64) -> Unit {
    Unit { label, si }
}

pub const NONE: Unit = unit("", 1.0);
pub const M: Unit = unit("m", 1.0);
pub const FT: Unit = unit("ft", M_PER_FT);
pub const IN: Unit = unit("in", M_PER_IN);
pub const S: Unit = unit("s", 1.0);
pub const H: Unit = unit("h", 3600.0);
pub const DEG: Unit = unit("deg", std::f64::consts::PI / 180.0);
pub const DEG_PER_30M: Unit = unit("deg/30 m", std::f64::consts::PI / 180.0 / 30.0);
pub const GPA: Unit = unit("GPa", 1e9);
pub const PSI: Unit = unit("psi", PA_PER_PSI);
pub const BAR: Unit = unit("bar", 1e5);
pub const KG_M3: Unit = unit("kg/m3", 1.0);
pub const PPG: Unit = unit("ppg", KG_M3_PER_PPG);
pub const KG_M: Unit = unit("kg/m", 1.0);
pub const KG: Unit = unit("kg", 1.0);
pub const M_S: Unit = unit("m/s", 1.0);
pub const M_S2: Unit = unit("m/s^2", 1.0);
pub const KNM: Unit = unit("kN*m", 1e3);
pub const KFTLBF: Unit = unit("kft*lbf", 1e3 * NM_PER_FTLBF);
pub const RPM: Unit = unit("rpm", crate::units::RAD_PER_S_PER_RPM);
pub const KW: Unit = unit("kW", 1e3);
pub const GPM: Unit = unit("gpm", M3_PER_GAL / 60.0);
pub const USD: Unit = unit("USD", 1.0);
pub const USD_DAY: Unit = unit("USD/day", 1.0);
pub const S_PER_M: Unit = unit("s/m", 1.0);
pub const CP: Unit = unit("cP", 1e-3);
pub const LBF_100FT2: Unit = unit("lbf/100ft2", 0.478_802_589_803_358);
pub const KG_M2: Unit = unit("kg*m^2", 1.0);
pub const NM_RAD: Unit = unit("N*m/rad", 1.0);
pub const N_S: Unit = unit("N*s", 1.0);
pub const PERCENT: Unit = unit("%", 0.01);
/// specific gravity, used for equivalent mud weights (1 sg = 1000 kg/m³)
pub const SG: Unit = unit("sg", 1000.0);
pub const PA_SN: Unit = unit("Pa*s^n", 1.0);

/// One input's envelope.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// dotted path, `*` for any list index
    pub field: &'static str,
    /// unit the bounds below are written in
    pub unit: Unit,
    pub hard_low: Bound,
    pub hard_high: Bound,
    /// plausible range (inclusive), in `unit`
    pub plausible: (f64, f64),
    /// where the ranges come from
    pub source: &'static str,
    /// what the value means, for the message (may be empty)
    pub hint: &'static str,
}

impl Range {
    pub fn hard_contains(&self, si: f64) -> bool {
        self.hard_low.scaled(self.unit.si).below_ok(si)
            && self.hard_high.scaled(self.unit.si).above_ok(si)
    }
    pub fn plausible_contains(&self, si: f64) -> bool {
        let (lo, hi) = self.plausible;
        si >= lo * self.unit.si * (1.0 - 1e-12) && si <= hi * self.unit.si * (1.0 + 1e-12)
    }
    /// "a value in (0, 40] m, greater than zero", "zero or more" and the like.
    pub fn describe_hard(&self) -> String {
        let n = super::check::format_number;
        let u = if self.unit.label.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit.label)
        };
        match (self.hard_low, self.hard_high) {
            (Bound::Open(0.0), Bound::Unbounded) => "a value greater than zero".into(),
            (Bound::Closed(0.0), Bound::Unbounded) => "zero or more, not negative".into(),
            (Bound::Closed(b), Bound::Unbounded) => format!("at least {}{u}", n(b)),
            (Bound::Open(b), Bound::Unbounded) => format!("more than {}{u}", n(b)),
            (Bound::Unbounded, Bound::Closed(b)) => format!("at most {}{u}", n(b)),
            (Bound::Unbounded, Bound::Open(b)) => format!("less than {}{u}", n(b)),
            (Bound::Unbounded, Bound::Unbounded) => "a finite number".into(),
            (lo, hi) => {
                let (open, a) = match lo {
                    Bound::Closed(b) => ('[', b),
                    Bound::Open(b) => ('(', b),
                    Bound::Unbounded => ('(', f64::NEG_INFINITY),
                };
                let (close, b) = match hi {
                    Bound::Closed(b) => (']', b),
                    Bound::Open(b) => (')', b),
                    Bound::Unbounded => (')', f64::INFINITY),
                };
                let positive = match lo {
                    Bound::Open(0.0) => ", greater than zero",
                    Bound::Closed(0.0) => ", not negative",
                    _ => "",
                };
                format!("a value in {open}{}, {}{close}{u}{positive}", n(a), n(b))
            }
        }
    }
    /// Why `si` (in SI) is outside the hard range: too high (with the value in the row's
    /// unit), too low, or not a number; then the range.
    pub fn outside(&self, si: f64) -> String {
        let range = format!("expected {}{}", self.describe_hard(), self.hint_suffix());
        if !si.is_finite() {
            return range;
        }
        let lo = self.hard_low.scaled(self.unit.si);
        let in_unit = si / self.unit.si;
        let number = if in_unit.abs() >= 1e5 || (in_unit != 0.0 && in_unit.abs() < 1e-2) {
            format!("{in_unit:.3e}")
        } else {
            format!("{in_unit:.1}")
        };
        // the value in the row's unit, where that differs from what the user sees anyway
        let shown = if self.unit.label.is_empty() {
            String::new()
        } else {
            format!(" ({number} {})", self.unit.label)
        };
        if !lo.below_ok(si) {
            if si < 0.0 && matches!(self.hard_low, Bound::Closed(0.0) | Bound::Open(0.0)) {
                format!("is negative: {range}")
            } else {
                format!("is too low{shown}: {range}")
            }
        } else {
            // the side it is on, without "not negative" or "greater than zero" beside it
            let range = range
                .replace(", not negative", "")
                .replace(", greater than zero", "");
            format!("is too high{shown}: {range}")
        }
    }

    pub fn describe_plausible(&self) -> String {
        let n = super::check::format_number;
        let u = if self.unit.label.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit.label)
        };
        format!("{} to {}{u}", n(self.plausible.0), n(self.plausible.1))
    }
    pub fn hint_suffix(&self) -> String {
        if self.hint.is_empty() {
            String::new()
        } else {
            format!(" ({})", self.hint)
        }
    }
}

use Bound::{Closed, Open, Unbounded};

const fn r(
    field: &'static str,
    unit: Unit,
    hard_low: Bound,
    hard_high: Bound,
    plausible: (f64, f64),
    source: &'static str,
    hint: &'static str,
) -> Range {
    Range {
        field,
        unit,
        hard_low,
        hard_high,
        plausible,
        source,
        hint,
    }
}

const STEEL: &str = "API Spec 5DP / Bourgoyne et al. (1986) Applied Drilling Engineering table 7.2: drill-pipe steel E ≈ 207 GPa, G ≈ 79 GPa, ρ ≈ 7850 kg/m³; other values are other alloys";
const FRICTION: &str = "Johancsik, Friesen & Dawson (1984) SPE-11380: 0.25–0.40 in open hole with water-based mud; Aadnøy et al. (2010) SPE-118997: 0.1–0.3 cased / oil-based";
const MUD: &str = "Bourgoyne et al. (1986) ch. 2 and Mitchell & Miska (2011) Fundamentals of Drilling Engineering ch. 4: drilling muds from about 8 ppg (water, 958 kg/m³) to 20 ppg (heavily weighted, 2400 kg/m³)";
const WAVES: &str = "DNV-RP-C205 (2019) 3.5: Hs above 15 m and periods outside 4–25 s are extreme on the Norwegian shelf (100-year Hs ≈ 15–16 m at Kvitebjørn, Haver 2002); 40 m is beyond any recorded wave";
const DEPTH: &str = "the longest wells drilled are about 15 km MD (Sakhalin Z-44 Chayvo, 12.7 km; Al Shaheen BD-04A, 12.3 km; Kola SG-3, 12.3 km TVD)";
const TUBULARS: &str = "API Spec 5DP and 7-1: drill pipe 2 3/8–6 5/8 in, collars 3 1/8–11 in, tool joints up to 8 1/2 in";
const THESIS: &str = "thesis chapter 5 and Table 1";
const RIG: &str = "IADC Drilling Manual (2015) and rig data sheets: top drives 0–250 rpm, stands of 1–4 joints of 9.1–9.6 m";
const ASSUMPTION: &str =
    "a stated assumption of this program, not a published number: set it for your rig";
const CONCEPTS: &str = "thesis sections 7.1–7.3 and Table 10, and the tool data sheets they cite";
const ECONOMICS: &str = "an assumption: the wells one rig drills in a campaign of about two years; set the wells your tool will serve";
const CAPITAL: &str = "an assumption of this program (order of magnitude, no vendor quote exists for a tool not yet built): set your vendor's estimate";
const RECOVERY: &str = "an assumption from the thesis's Table 10 consequence-of-failure notes (PDM tool: tripping required; swivel sub: the string below a failed sub stops turning; rotating IRN: maintenance on the rig floor, no trip)";
const SIM: &str = "numerical settings of the connection simulator; the ranges keep the model meaningful (elements shorter than the string, damping ratios of structures 0.1–20 %, Chopra 2012)";
const VIB: &str = "thesis chapter 6 and Table 8; Dareing & Livesay (1968)";
const SCORING: &str = "thesis section 7.4, Figure 35 (scores 0–10)";
const CUSTOM: &str = "the concept's own data sheet: a concept defined in the study has no default";
const BITS: &str = "standard bit sizes 3 7/8–26 in (IADC/API series; KingPDC, \"PDC drill bit sizes\"), conductor holes to 36 in; a marine riser is 18 3/4–21 in inside (thesis footnote 20: 18 3/4 in)";
const RHEOLOGY: &str = "Rigzone, \"How to perform mud testing during drilling operations\": oil- and synthetic-based muds PV 15–35 cP, YP 10–25 lbf/100ft2; water-based muds reach PV 5 cP and YP 0, heavy muds PV 80 cP and YP 50 lbf/100ft2 (Bourgoyne et al. 1986 ch. 4 examples)";
const COMPRESSIBILITY: &str = "Turri (2003), Drilling Fluid Compressibility: water 3.0e-6/psi (2.3 GPa), oil 5.0e-6/psi (1.4 GPa), solids 0.2e-6/psi, so muds have K ≈ 1.4–2.5 GPa; an effective modulus that includes the compliance of the casing and the rock is lower";
const CONNECTIONS: &str = "one connection per stand: a 15 km well drilled in 27 m stands has about 550 drilling connections, and 30 trips through it about 16,500 trip connections";
const ENVELOPE_SEARCH: &str = "a numerical setting of the envelope search (the book's operating-envelope page gives each default's reason): finer settings cost more simulated connections";
const EXCITATION: &str = "Spanos, Chevallier, Politis & Payne (2003) Shock Vib. Dig. 35(2): a rotating string is forced once per turn (mass imbalance, a bent or eccentric BHA, whirl), a roller-cone bit three times on bottom; the thesis's 0.25 (eq. 6.40) is an assumed stick every 4th turn";
const BIT_STICK: &str = "Kyllingstad & Halsey (1988) SPE Drilling Eng. 3(4): a bit that keeps stopping while the top turns is in full torsional stick-slip, and spins up to several times the surface speed in between; the default 1 % (about a second of a two-minute connection) tells that from one brief stop, such as the swivel sub's deliberate stop";
const WINDOW: &str = "Bourgoyne et al. (1986) ch. 6: pore pressure from depleted (below 1 sg) through normal (0.433–0.465 psi/ft, 1.00–1.07 sg) to abnormal, and fracture pressure, both below the overburden of about 1 psi/ft (2.3 sg); rock is at most about 3 g/cm³, so no gradient reaches 3.5 sg";

/// Every input with a physical meaning. Fields not listed only have to be finite.
pub const ENVELOPE: &[Range] = &[
    // the well and the string
    r("friction", NONE, Closed(0.0), Open(1.5), (0.1, 0.5), FRICTION, "friction factor μ"),
    r("buoyancy_factor", NONE, Open(0.0), Closed(1.0), (0.69, 0.88), MUD, "1 − ρ_mud/ρ_steel: 0.88 for 8 ppg, 0.69 for 20 ppg"),
    r("mud_density", PPG, Closed(0.0), Closed(40.0), (8.0, 20.0), MUD, ""),
    r("gravity", M_S2, Open(0.0), Closed(30.0), (9.78, 9.84), "standard gravity 9.80665 m/s² (CGPM 1901); 9.78–9.83 m/s² from the equator to the poles", ""),
    r("step", M, Open(0.0), Unbounded, (0.1, 30.0), "the thesis's 1 m step (Table 1); a step longer than a section blurs it", ""),
    r("restore_fraction", NONE, Open(0.0), Closed(1.0), (0.25, 1.0), THESIS, "f in eq. 5.30: the share of the twist restored each stick-slip cycle (thesis: 2/3)"),
    r("heave.height", M, Open(0.0), Closed(40.0), (0.1, 15.0), WAVES, "crest-to-trough heave of the rig floor"),
    r("heave.period", S, Closed(1.0), Closed(40.0), (4.0, 25.0), WAVES, ""),
    r("steel.youngs_modulus", GPA, Open(0.0), Closed(1000.0), (190.0, 215.0), STEEL, ""),
    r("steel.shear_modulus", GPA, Open(0.0), Closed(500.0), (75.0, 84.0), STEEL, ""),
    r("steel.density", KG_M3, Open(0.0), Closed(25000.0), (7750.0, 7900.0), STEEL, ""),
    r("well.kick_off", M, Closed(0.0), Closed(25000.0), (0.0, 5000.0), DEPTH, "measured depth of the kick-off point"),
    r("well.build_rate", DEG_PER_30M, Closed(0.0), Closed(100.0), (0.0, 10.0), "Mitchell & Miska (2011) ch. 10: long- and medium-radius builds 1–10 deg/30 m; short radius goes beyond", ""),
    r("well.sail_angle", DEG, Closed(0.0), Closed(180.0), (0.0, 95.0), "inclinations above about 95 deg point the hole upward", "an inclination"),
    r("well.total_depth", M, Open(0.0), Closed(25000.0), (100.0, 15000.0), DEPTH, "measured depth of the bit"),
    r("string.*.length", M, Open(0.0), Closed(25000.0), (1.0, 15000.0), DEPTH, ""),
    r("string.*.od", IN, Open(0.0), Closed(40.0), (2.375, 11.0), TUBULARS, "outer diameter of the body"),
    r("string.*.id", IN, Closed(0.0), Closed(40.0), (0.0, 10.0), TUBULARS, "inner diameter"),
    r("string.*.contact_od", IN, Open(0.0), Closed(40.0), (2.375, 12.25), TUBULARS, "tool-joint or collar OD"),
    r("string.*.weight", KG_M, Open(0.0), Closed(2000.0), (4.0, 500.0), TUBULARS, "linear weight in air"),
    r("string.*.make_up_torque", KNM, Open(0.0), Closed(1000.0), (5.0, 150.0), "API RP 7G: make-up torques of 2 3/8–6 5/8 in connections, about 5–150 kN·m (5 in NC50 about 30,000 ft·lbf, 40.7 kN·m)", "make-up torque of the section's connections"),
    r("sweeps.lengths.*", M, Open(0.0), Closed(25000.0), (100.0, 15000.0), DEPTH, ""),
    r("sweeps.waves.*.0", M, Open(0.0), Closed(40.0), (0.1, 15.0), WAVES, "wave height"),
    r("sweeps.waves.*.1", S, Closed(1.0), Closed(40.0), (4.0, 25.0), WAVES, "wave period"),
    // tool concepts
    r("concepts.required_torque", KNM, Open(0.0), Closed(1000.0), (1.0, 150.0), CONCEPTS, ""),
    r("concepts.required_rpm", RPM, Closed(0.0), Closed(2000.0), (0.0, 400.0), RIG, ""),
    r("concepts.make_up_torque", KNM, Open(0.0), Closed(1000.0), (5.0, 150.0), "API RP 7G: make-up torques of 2 3/8–6 5/8 in connections, about 5–150 kN·m (thesis 7.1.2: 59.09 kN·m)", ""),
    r("concepts.breakout_fraction", NONE, Open(0.0), Closed(1.5), (0.7, 1.2), "thesis 7.1.2: break-out torque is 0.8–0.9 of make-up", "break-out torque / make-up torque"),
    r("concepts.interval_top", M, Closed(0.0), Closed(25000.0), (0.0, 15000.0), DEPTH, ""),
    r("concepts.interval_bottom", M, Open(0.0), Closed(25000.0), (0.0, 15000.0), DEPTH, ""),
    r("concepts.connection.stand_length", M, Open(0.0), Closed(60.0), (9.0, 40.0), RIG, "a single is about 9.1 m (30 ft), a triple stand about 27–29 m (90–95 ft)"),
    r("concepts.connection.rig_rate_usd_per_day", USD_DAY, Closed(0.0), Closed(1.0e7), (5.0e4, 1.5e6), "IHS/S&P Global rig day-rate indices 2015–2025: floaters 150,000–500,000 USD/day (spread rates up to about 1.5 million)", ""),
    r("concepts.connection.transition", S, Closed(0.0), Closed(3600.0), (0.0, 120.0), CONCEPTS, ""),
    r("concepts.connection.swivel_activation", S, Closed(0.0), Closed(3600.0), (0.0, 120.0), CONCEPTS, ""),
    r("concepts.connection.irn_make_up", S, Closed(0.0), Closed(3600.0), (0.0, 120.0), CONCEPTS, ""),
    r("concepts.connection.lost_time_per_event", H, Closed(0.0), Closed(100.0), (0.0, 12.0), "no default: only your own records know it (daily drilling reports, rig sensor data); 12 h is about a trip to change a BHA tool a jolt damaged", "rig time lost to one stick-slip event in the slips"),
    r("concepts.economics.wells", NONE, Open(0.0), Closed(1000.0), (1.0, 50.0), ECONOMICS, "wells over which capital and development are amortised"),
    r("concepts.connection.drilling_connections", NONE, Closed(0.0), Closed(1.0e6), (0.0, 2000.0), CONNECTIONS, "drilling connections per well in the slip interval"),
    r("concepts.connection.trip_connections", NONE, Closed(0.0), Closed(1.0e7), (0.0, 20000.0), CONNECTIONS, "trip connections per well in the slip interval"),
    r("concepts.pdm_tool.install_depth", M, Closed(0.0), Closed(25000.0), (0.0, 1000.0), "thesis 7.1.2: the tool sits in the riser, about 100 m below the rig floor", ""),
    r("concepts.pdm_tool.circulating_loss", PSI, Closed(0.0), Closed(20000.0), (0.0, 5000.0), "Bourgoyne et al. (1986) ch. 4: circulating system losses of 1000–4000 psi", ""),
    r("concepts.pdm_tool.gear_efficiency", NONE, Open(0.0), Closed(1.0), (0.9, 1.0), "planetary stages run at 0.95–0.98 each (Müller 1982, Die Umlaufgetriebe)", ""),
    r("concepts.pdm_tool.gear_ratio", NONE, Closed(1.0), Closed(100.0), (1.0, 10.0), "single planetary stages run 3–10 (thesis 7.1.1); a reducer has a ratio of at least 1", "output = motor speed / ratio"),
    r("concepts.pdm_tool.gear_ratios.*", NONE, Closed(1.0), Closed(100.0), (1.0, 10.0), "single planetary stages run 3–10 (thesis 7.1.1); a reducer has a ratio of at least 1", "output = motor speed / ratio"),
    r("concepts.pdm_tool.motors", NONE, Closed(1.0), Closed(64.0), (1.0, 8.0), CONCEPTS, ""),
    r("concepts.pdm_tool.max_motors", NONE, Closed(1.0), Closed(64.0), (1.0, 8.0), CONCEPTS, ""),
    r("concepts.pdm_tool.flow", GPM, Open(0.0), Closed(10000.0), (50.0, 1500.0), "Baker Hughes Navi-Drill handbook: motor flow ranges 50–1500 gpm", ""),
    r("concepts.pdm_tool.flow_step", GPM, Open(0.0), Closed(1000.0), (1.0, 50.0), CONCEPTS, ""),
    r("concepts.pdm_tool.pumps", NONE, Closed(1.0), Closed(64.0), (1.0, 4.0), RIG, ""),
    r("concepts.pdm_tool.pumps_available", NONE, Closed(1.0), Closed(64.0), (1.0, 4.0), RIG, ""),
    r("concepts.pdm_tool.liner", IN, Open(0.0), Closed(12.0), (4.0, 8.0), "NOV 12-P-160 data sheet: liners 4 1/2–7 1/2 in", ""),
    r("concepts.pdm_tool.spm", NONE, Open(0.0), Closed(300.0), (20.0, 150.0), "NOV 12-P-160 data sheet: rated 120 spm", "pump speed in strokes per minute"),
    r("concepts.pdm_tool.spm_step", NONE, Open(0.0), Closed(50.0), (0.1, 10.0), CONCEPTS, "strokes per minute"),
    r("concepts.pdm_tool.installation_per_run", H, Closed(0.0), Closed(48.0), (0.0, 2.0), CONCEPTS, ""),
    r("concepts.pdm_tool.mass", KG, Closed(0.0), Closed(1.0e5), (50.0, 5000.0), CONCEPTS, ""),
    r("concepts.pdm_tool.capex_usd", USD, Closed(0.0), Closed(1.0e9), (1.0e4, 1.0e7), CAPITAL, "purchase of one tool once developed"),
    r("concepts.pdm_tool.development_usd", USD, Closed(0.0), Closed(1.0e10), (1.0e5, 5.0e7), CAPITAL, "development and certification before the first well"),
    r("concepts.pdm_tool.failure_probability", NONE, Closed(0.0), Closed(1.0), (0.0, 0.01), ASSUMPTION, "per connection: the tool stops turning the string"),
    r("concepts.pdm_tool.failure_recovery", H, Closed(0.0), Closed(1000.0), (0.0, 72.0), RECOVERY, "rig time to recover from one failure of the tool"),
    r("concepts.swivel_sub.locked_torque_rating", KNM, Open(0.0), Closed(1000.0), (5.0, 150.0), CONCEPTS, ""),
    r("concepts.swivel_sub.activation_stop", S, Closed(0.0), Closed(60.0), (0.0, 5.0), "thesis 7.2: \"a matter of seconds\"", ""),
    r("concepts.swivel_sub.bearing_friction", NONE, Closed(0.0), Closed(1.0), (0.001, 0.2), "SKF rolling bearing catalogue: 0.001–0.005 rolling; plain bearings 0.05–0.2", ""),
    r("concepts.swivel_sub.bearing_diameter", IN, Open(0.0), Closed(40.0), (2.0, 8.0), TUBULARS, ""),
    r("concepts.swivel_sub.unit_mass", KG, Closed(0.0), Closed(1.0e4), (5.0, 200.0), CONCEPTS, ""),
    r("concepts.swivel_sub.unit_cost_usd", USD, Closed(0.0), Closed(1.0e7), (500.0, 100000.0), CONCEPTS, ""),
    r("concepts.swivel_sub.failure_probability", NONE, Closed(0.0), Closed(1.0), (0.0, 0.01), ASSUMPTION, "per sub and trip: a leak or a sub that stops swivelling"),
    r("concepts.swivel_sub.development_usd", USD, Closed(0.0), Closed(1.0e10), (1.0e5, 5.0e7), CAPITAL, "development and certification before the first well"),
    r("concepts.swivel_sub.failure_recovery", H, Closed(0.0), Closed(1000.0), (0.0, 72.0), RECOVERY, "rig time to recover from one failed sub"),
    r("concepts.rotating_irn.rkb_max_speed", RPM, Open(0.0), Closed(1000.0), (10.0, 300.0), CONCEPTS, ""),
    r("concepts.rotating_irn.rkb_max_torque", KFTLBF, Open(0.0), Closed(1000.0), (5.0, 150.0), CONCEPTS, ""),
    r("concepts.rotating_irn.rkb_power", KW, Open(0.0), Closed(10000.0), (50.0, 2500.0), CONCEPTS, ""),
    r("concepts.rotating_irn.tong_make_up", KFTLBF, Open(0.0), Closed(1000.0), (10.0, 150.0), CONCEPTS, ""),
    r("concepts.rotating_irn.tong_break_out", KFTLBF, Open(0.0), Closed(1000.0), (10.0, 150.0), CONCEPTS, ""),
    r("concepts.rotating_irn.spin_speed_difference", RPM, Open(0.0), Closed(500.0), (5.0, 100.0), CONCEPTS, ""),
    r("concepts.rotating_irn.thread_turns", NONE, Open(0.0), Closed(100.0), (2.0, 12.0), "API Spec 7-2 rotary shouldered connections: 4–6 threads per inch over a 3–5 in pin", "turns to spin a connection out or in"),
    r("concepts.rotating_irn.conventional_spin_speed", RPM, Open(0.0), Closed(500.0), (20.0, 150.0), ASSUMPTION, "today's spin-out and spin-in of a free stand"),
    r("concepts.rotating_irn.top_drive_max_speed", RPM, Open(0.0), Closed(1000.0), (100.0, 300.0), RIG, ""),
    r("concepts.rotating_irn.mass", KG, Closed(0.0), Closed(1.0e5), (100.0, 20000.0), CONCEPTS, ""),
    r("concepts.rotating_irn.installation", H, Closed(0.0), Closed(1000.0), (0.0, 48.0), CONCEPTS, ""),
    r("concepts.rotating_irn.capex_usd", USD, Closed(0.0), Closed(1.0e9), (1.0e5, 2.0e7), CAPITAL, "purchase of the rotating kelly bushing and the rotating tong once developed"),
    r("concepts.rotating_irn.development_usd", USD, Closed(0.0), Closed(1.0e10), (1.0e5, 5.0e7), CAPITAL, "development and certification before the first well"),
    r("concepts.rotating_irn.failure_probability", NONE, Closed(0.0), Closed(1.0), (0.0, 0.01), ASSUMPTION, "per connection: the RKB or the rotating tong fails"),
    r("concepts.rotating_irn.failure_recovery", H, Closed(0.0), Closed(1000.0), (0.0, 72.0), RECOVERY, "rig time to recover from one failure"),
    r("concepts.custom.*.max_rpm", RPM, Open(0.0), Closed(1000.0), (10.0, 300.0), CUSTOM, "the fastest the concept turns the string"),
    r("concepts.custom.*.max_torque", KFTLBF, Open(0.0), Closed(1000.0), (5.0, 150.0), CUSTOM, "the largest torque the concept turns the string against"),
    r("concepts.custom.*.power", KW, Open(0.0), Closed(10000.0), (50.0, 2500.0), CUSTOM, "the power the concept delivers to the string"),
    r("concepts.custom.*.pattern.stop", S, Open(0.0), Closed(60.0), (0.1, 5.0), "thesis 7.2: the swivel sub's stop is \"a matter of seconds\"", "the stop at mean sea level before the twist is restored"),
    r("concepts.custom.*.install_depth", M, Closed(0.0), Closed(25000.0), (0.0, 1000.0), CUSTOM, "measured depth of a downhole concept"),
    r("concepts.custom.*.sequence.*.time", S, Closed(0.0), Closed(3600.0), (0.0, 120.0), "thesis Table 10: 5–10 s per step of today's concepts", "time the step adds to a connection"),
    r("concepts.custom.*.installation_per_trip", H, Closed(0.0), Closed(1000.0), (0.0, 48.0), CUSTOM, "installation and removal per trip"),
    r("concepts.custom.*.capex_usd", USD, Closed(0.0), Closed(1.0e9), (1.0e3, 5.0e7), CUSTOM, "purchase and fit-out"),
    r("concepts.custom.*.reliability_per_connection", NONE, Closed(0.0), Closed(1.0), (0.99, 1.0), CUSTOM, "probability that one connection runs without a failure of the concept"),
    r("concepts.custom.*.development_usd", USD, Closed(0.0), Closed(1.0e10), (0.0, 5.0e7), CUSTOM, "development and certification before the first well"),
    r("concepts.custom.*.failure_recovery", H, Closed(0.0), Closed(1000.0), (0.0, 72.0), CUSTOM, "rig time to recover from one failure of the concept"),
    r("concepts.custom.*.mass", KG, Closed(0.0), Closed(1.0e5), (10.0, 20000.0), CUSTOM, ""),
    r("concepts.custom.*.scores.*", NONE, Closed(0.0), Closed(10.0), (0.0, 10.0), SCORING, "a score from 0 (catastrophic) to 10 (optimal), thesis Figure 35"),
    // the operating envelope
    r("envelope.step", M, Open(0.0), Closed(25000.0), (50.0, 2000.0), ENVELOPE_SEARCH, "spacing of the bit depths"),
    r("envelope.rpm_resolution", RPM, Open(0.0), Closed(100.0), (1.0, 20.0), ENVELOPE_SEARCH, "width to which the simulated speed requirement is refined"),
    r("envelope.rpm_max", RPM, Open(0.0), Closed(1000.0), (100.0, 400.0), RIG, "the fastest surface speed searched"),
    r("envelope.rpm_scan_step", RPM, Open(0.0), Closed(500.0), (5.0, 50.0), ENVELOPE_SEARCH, "spacing of the first scan over surface speed"),
    r("envelope.heave_resolution", M, Open(0.0), Closed(10.0), (0.01, 0.5), ENVELOPE_SEARCH, "width to which a heave limit is refined"),
    r("envelope.excitations_per_rotation", NONE, Open(0.0), Closed(100.0), (0.1, 10.0), EXCITATION, "torsional excitations per turn of the string, for the resonance bands"),
    r("envelope.max_bit_stuck_share", NONE, Closed(0.0), Closed(1.0), (0.0, 0.5), BIT_STICK, "share of the connection the bit may stand still at a concept's speed"),
    // surge and swab
    r("hydraulics.hole.*.to", M, Open(0.0), Closed(25000.0), (1.0, 15000.0), DEPTH, "measured depth of the interval's bottom"),
    r("hydraulics.hole.*.diameter", IN, Open(0.0), Closed(60.0), (3.875, 36.0), BITS, "open-hole or casing inside diameter"),
    r("hydraulics.mud_density", PPG, Open(0.0), Closed(40.0), (8.0, 20.0), MUD, ""),
    r("hydraulics.plastic_viscosity", CP, Closed(0.0), Closed(1000.0), (5.0, 80.0), RHEOLOGY, "Bingham plastic viscosity"),
    r("hydraulics.yield_point", LBF_100FT2, Closed(0.0), Closed(500.0), (0.0, 50.0), RHEOLOGY, "Bingham yield point"),
    r("hydraulics.power_law.n", NONE, Open(0.0), Closed(2.0), (0.2, 1.0), "API RP 13D (2010) and Bourgoyne et al. (1986) ch. 4: drilling muds are shear-thinning, n ≈ 0.2–0.9; above 1 a fluid thickens with shear", "flow behaviour index"),
    r("hydraulics.power_law.k", PA_SN, Open(0.0), Closed(1000.0), (0.05, 20.0), "API RP 13D (2010) and Bourgoyne et al. (1986) ch. 4 examples: K ≈ 0.05–20 Pa·s^n for drilling muds", "consistency index"),
    r("hydraulics.bulk_modulus", GPA, Open(0.0), Closed(10.0), (0.5, 2.6), COMPRESSIBILITY, ""),
    r("hydraulics.speed_of_sound", M_S, Open(0.0), Closed(3000.0), (800.0, 1600.0), "thesis 2.4.2: \"the speed of sound in mud is in the range of 1500 meters per second\"; Turri's (2003) oil-based muds give 1100–1300 m/s", ""),
    r("hydraulics.pore_pressure", SG, Open(0.0), Closed(3.5), (0.5, 2.3), WINDOW, "as an equivalent mud weight: pressure / (g·TVD) at the bit"),
    r("hydraulics.fracture_pressure", SG, Open(0.0), Closed(3.5), (0.8, 2.5), WINDOW, "as an equivalent mud weight: pressure / (g·TVD) at the bit"),
    r("hydraulics.back_pressure", PSI, Closed(0.0), Closed(20000.0), (0.0, 1500.0), "API 16A: BOP stacks are rated 2,000–20,000 psi, so no surface back pressure exceeds 20,000 psi; MPD back pressure during connections is a few hundred psi (above 1,500 psi is an assumption of what is unusual)", "gauge, on the annulus at the surface"),
    r("hydraulics.cell_length", M, Open(0.0), Closed(1000.0), (1.0, 100.0), "numerical setting of the transient annulus model: at 20 m the bottom-hole pressure range of the base case lies 2.3–2.7 % above a 1.25 m-cell reference (10 m: within 0.3 %)", ""),
    // simulator
    r("simulation.element_length", M, Open(0.0), Closed(1000.0), (1.0, 100.0), SIM, ""),
    r("simulation.static_friction", NONE, Closed(0.0), Open(1.5), (0.1, 0.5), FRICTION, "static friction factor μ_s"),
    r("simulation.kinetic_friction", NONE, Closed(0.0), Open(1.5), (0.1, 0.5), FRICTION, "kinetic friction factor μ_k"),
    r("simulation.stribeck_velocity", M_S, Open(0.0), Closed(10.0), (0.001, 0.5), "Armstrong-Hélouvry et al. (1994) Automatica 30(7): Stribeck velocities of 1e-3–0.5 m/s", ""),
    r("simulation.stribeck_exponent", NONE, Open(0.0), Closed(10.0), (0.5, 2.0), "Armstrong-Hélouvry et al. (1994): 0.5–2 (2 Gaussian)", ""),
    r("simulation.viscous_friction_s_per_m", S_PER_M, Closed(0.0), Closed(100.0), (0.0, 1.0), SIM, ""),
    r("simulation.axial_damping_ratio", NONE, Closed(0.0), Closed(1.0), (0.001, 0.2), SIM, ""),
    r("simulation.torsional_damping_ratio", NONE, Closed(0.0), Closed(1.0), (0.001, 0.2), SIM, ""),
    r("simulation.time_step", S, Open(0.0), Closed(1.0), (1e-6, 0.01), SIM, ""),
    r("simulation.output_interval", S, Open(0.0), Closed(10.0), (0.001, 1.0), SIM, ""),
    r("simulation.slip_velocity", M_S, Open(0.0), Closed(10.0), (0.01, 1.0), SIM, ""),
    r("simulation.rest_velocity", M_S, Open(0.0), Closed(10.0), (0.001, 0.1), SIM, ""),
    r("simulation.min_stick_time", S, Closed(0.0), Closed(60.0), (0.0, 2.0), SIM, ""),
    r("simulation.jonswap.significant_height", M, Open(0.0), Closed(40.0), (0.1, 15.0), WAVES, ""),
    r("simulation.jonswap.peak_period", S, Closed(1.0), Closed(40.0), (3.0, 25.0), WAVES, ""),
    r("simulation.jonswap.gamma", NONE, Closed(1.0), Closed(20.0), (1.0, 7.0), "DNV-RP-C205 3.5.5: γ from 1 (Pierson–Moskowitz) to 5, 3.3 the JONSWAP mean; above 7 is unusual", "peak enhancement factor"),
    r("simulation.jonswap.components", NONE, Closed(10.0), Closed(5000.0), (50.0, 2000.0), SIM, "harmonic components"),
    // torsional vibration
    r("vibration.excitations_per_rotation", NONE, Open(0.0), Closed(100.0), (0.1, 10.0), VIB, "f_e, excitations per bit rotation (thesis 0.25)"),
    r("vibration.top_inertia", KG_M2, Closed(0.0), Unbounded, (0.0, 1.0e12), VIB, ""),
    r("vibration.top_stiffness", NM_RAD, Closed(0.0), Unbounded, (0.0, 1.0e12), VIB, ""),
    r("vibration.bha_inertia", KG_M2, Closed(0.0), Closed(1.0e6), (0.0, 1000.0), VIB, ""),
    r("vibration.rpm_min", NONE, Closed(0.0), Closed(10000.0), (0.0, 400.0), VIB, "rpm"),
    r("vibration.rpm_max", NONE, Open(0.0), Closed(10000.0), (10.0, 1000.0), VIB, "rpm"),
    r("vibration.rpm_step", NONE, Open(0.0), Closed(1000.0), (0.01, 10.0), VIB, "rpm"),
    r("vibration.points", NONE, Closed(2.0), Closed(1.0e6), (10.0, 10000.0), VIB, "points along the string"),
    r("vibration.resonance_margin", NONE, Closed(0.0), Open(1.0), (0.02, 0.3), VIB, "half-width of a resonance band as a share of its RPM"),
    r("vibration.shear_wave_speed", M_S, Open(0.0), Closed(10000.0), (3000.0, 3300.0), "steel: √(G/ρ) = √(79.3 GPa / 7850 kg/m³) = 3178 m/s; the thesis uses 10400 ft/s = 3170 m/s", ""),
    r("vibration.damping.*.1", N_S, Closed(0.0), Closed(1.0e6), (0.0, 1000.0), VIB, "γ"),
    r("vibration.response_cases.*.damping.*.1", N_S, Closed(0.0), Closed(1.0e6), (0.0, 1000.0), VIB, "γ"),
    // operability
    r("operability.natural_period", S, Open(0.0), Closed(100.0), (5.0, 40.0), "DNV-RP-C205 (2019) 7.3 and Faltinsen (1990) ch. 5: drillships heave at about 8–12 s, semi-submersibles at 17–25 s", "natural heave period"),
    r("operability.damping_ratio", NONE, Open(0.0), Closed(2.0), (0.05, 0.5), "Faltinsen (1990) ch. 5: viscous heave damping of floaters gives resonant RAOs of about 1–10 m/m (ζ ≈ 0.05–0.5)", "heave damping ratio ζ"),
    r("operability.time_in_slips", S, Open(0.0), Closed(3600.0), (30.0, 600.0), "IADC Drilling Manual (2015): a tripping connection keeps the string in slips for about 1–5 min", "time in slips per connection"),
    r("operability.window", H, Open(0.0), Closed(720.0), (1.0, 72.0), "DNV-ST-N001 (2016) 2.6: operations up to 72 h are weather-restricted and planned on forecasts", "weather window an operation needs"),
    r("operability.trips_per_well", NONE, Closed(0.0), Closed(1000.0), (1.0, 30.0), "a well of 4–6 hole sections needs a bit trip and a casing run per section, more with bit changes", "trips per well"),
    r("operability.gamma", NONE, Closed(1.0), Closed(20.0), (1.0, 7.0), "DNV-RP-C205 3.5.5: γ from 1 (Pierson–Moskowitz) to 5, 3.3 the JONSWAP mean; above 7 is unusual", "peak enhancement factor"),
    r("operability.spot_check_connections", NONE, Closed(0.0), Closed(1000.0), (0.0, 50.0), SIM, "irregular-sea connections per sea state"),
    // trade study
    r("scoring.weights.*", NONE, Closed(0.0), Closed(1.0e6), (0.0, 100.0), SCORING, "a relative weight, normalised with the others to sum 1"),
    r("scoring.samples", NONE, Closed(0.0), Closed(1.0e7), (0.0, 1.0e6), SCORING, "Monte-Carlo samples"),
    r("scoring.spread", NONE, Closed(0.0), Open(1.0), (0.05, 0.5), SCORING, "each weight × (1 ± spread)"),
    r("criteria.*.weight", NONE, Closed(0.0), Closed(1.0e6), (0.0, 100.0), SCORING, "a relative weight, normalised with the others to sum 1"),
    r("criteria.*.scores.*", NONE, Closed(0.0), Closed(10.0), (0.0, 10.0), SCORING, "a score from 0 (catastrophic) to 10 (optimal), thesis Figure 35"),
    r("criteria.*.derived.scale.score.*", NONE, Closed(0.0), Closed(10.0), (0.0, 10.0), SCORING, "a score from 0 (catastrophic) to 10 (optimal), thesis Figure 35"),
    // catalogues
    r("motors.*.od", IN, Open(0.0), Closed(40.0), (1.5, 11.5), "Baker Hughes Navi-Drill handbook: motors 1 11/16–11 1/4 in", ""),
    r("motors.*.flow_min", GPM, Closed(0.0), Closed(10000.0), (0.0, 2000.0), "Baker Hughes Navi-Drill handbook", ""),
    r("motors.*.flow_max", GPM, Open(0.0), Closed(10000.0), (10.0, 2000.0), "Baker Hughes Navi-Drill handbook", ""),
    r("motors.*.speed_droop", NONE, Closed(0.0), Open(1.0), (0.0, 0.5), "Baker Hughes Navi-Drill handbook: 10–30 % speed loss at full load", ""),
    r("motors.*.operational.differential_pressure", PSI, Open(0.0), Closed(20000.0), (100.0, 3000.0), "Baker Hughes Navi-Drill handbook", ""),
    r("motors.*.maximum.differential_pressure", PSI, Open(0.0), Closed(20000.0), (100.0, 4000.0), "Baker Hughes Navi-Drill handbook", ""),
    r("motors.*.mass", KG, Open(0.0), Closed(1.0e5), (10.0, 10000.0), "Baker Hughes Navi-Drill handbook", ""),
    r("pumps.*.cylinders", NONE, Closed(1.0), Closed(12.0), (1.0, 6.0), "NOV and Gardner Denver pump data sheets: duplex to hex pumps", ""),
    r("pumps.*.stroke", IN, Open(0.0), Closed(60.0), (6.0, 16.0), "NOV 12-P-160: 12 in stroke", ""),
    r("pumps.*.rated_spm", NONE, Open(0.0), Closed(500.0), (40.0, 200.0), "NOV 12-P-160: 120 spm", "strokes per minute"),
    r("pumps.*.mechanical_efficiency", NONE, Open(0.0), Closed(1.0), (0.8, 0.95), "Bourgoyne et al. (1986) ch. 4: about 0.9", ""),
    r("pumps.*.volumetric_efficiency", NONE, Open(0.0), Closed(1.0), (0.85, 1.0), "Bourgoyne et al. (1986) ch. 4: 0.9–0.97 for triplex pumps", ""),
    r("pumps.*.liners.*.diameter", IN, Open(0.0), Closed(20.0), (3.0, 9.0), "NOV 12-P-160 data sheet", ""),
    r("pumps.*.liners.*.max_discharge_pressure", PSI, Open(0.0), Closed(20000.0), (1000.0, 7500.0), "NOV 12-P-160 data sheet", ""),
];

/// The envelope of a field path: `string.3.od` finds `string.*.od`, and a tuple's element
/// keeps its index (`sweeps.waves.2.1` finds `sweeps.waves.*.1`); a weight named after its
/// criterion (`scoring.weights.Cost`) finds `scoring.weights.*`.
pub fn lookup(field: &str) -> Option<&'static Range> {
    let segments: Vec<&str> = field.split('.').collect();
    let is_index = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_digit());
    let star = |keep_last: bool| -> String {
        segments
            .iter()
            .enumerate()
            .map(|(i, s)| {
                if is_index(s) && !(keep_last && i + 1 == segments.len()) {
                    "*"
                } else {
                    s
                }
            })
            .collect::<Vec<_>>()
            .join(".")
    };
    let find = |key: &str| ENVELOPE.iter().find(|r| r.field == key);
    find(&star(true))
        .or_else(|| find(&star(false)))
        .or_else(|| {
            let head = segments.get(..segments.len().checked_sub(1)?)?.join(".");
            if head == "scoring.weights" {
                find("scoring.weights.*")
            } else {
                None
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_plausible_range_lies_inside_its_hard_range_and_is_ordered() {
        for r in ENVELOPE {
            let (lo, hi) = r.plausible;
            assert!(lo <= hi, "{}: plausible {lo} > {hi}", r.field);
            // an open hard bound may coincide with a plausible end (e.g. a zero plausible
            // lower end above an open zero); test points just inside
            let k = r.unit.si;
            let inside = |v: f64| r.hard_contains(v * k);
            assert!(
                inside(lo) || inside(lo + 1e-9 * (1.0 + lo.abs())),
                "{}: plausible low {lo} outside the hard range",
                r.field
            );
            assert!(
                inside(hi) || inside(hi - 1e-9 * (1.0 + hi.abs())),
                "{}: plausible high {hi} outside the hard range",
                r.field
            );
            assert!(!r.source.is_empty(), "{} has no source", r.field);
        }
    }

    #[test]
    fn fields_are_unique_and_lookup_folds_indices() {
        for (i, a) in ENVELOPE.iter().enumerate() {
            for b in &ENVELOPE[i + 1..] {
                assert_ne!(a.field, b.field, "listed twice");
            }
        }
        assert_eq!(lookup("string.3.od").map(|r| r.field), Some("string.*.od"));
        assert_eq!(
            lookup("scoring.weights.Cost").map(|r| r.field),
            Some("scoring.weights.*")
        );
        assert!(lookup("name").is_none());
    }

    #[test]
    fn the_issue_examples_are_where_they_should_be() {
        // friction ≥ 1.5 is impossible, 0.6 is unusual
        let f = lookup("friction").map(|r| (r.hard_contains(1.5), r.plausible_contains(0.6)));
        assert_eq!(f, Some((false, false)));
        // a 16 m wave is legal but unusual; 41 m is impossible; 1e9 m is impossible
        let h = lookup("heave.height");
        assert_eq!(
            h.map(|r| (r.hard_contains(16.0), r.plausible_contains(16.0))),
            Some((true, false))
        );
        assert_eq!(h.map(|r| r.hard_contains(1e9)), Some(false));
        // 8 ppg = 958.6 kg/m³ is plausible; 7.5 ppg is not
        let m = lookup("mud_density");
        assert_eq!(
            m.map(|r| (
                r.plausible_contains(958.7),
                r.plausible_contains(7.5 * KG_M3_PER_PPG)
            )),
            Some((true, false))
        );
    }
}
