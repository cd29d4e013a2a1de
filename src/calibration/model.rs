//! The model side of the calibration: free parameters, the effect library and the
//! prediction of the measured FRFs (seat-pan apparent mass seat_Fz/seat_az,
//! seat-to-head transmissibility head_az/seat_az and the normalised spine transfer
//! L5S1_Fc/seat_az, see [`QUASI_STATIC_HZ`]) for a parameter vector.

use super::welch;
use crate::mechanics::kinematics::Kinematics;
use crate::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters, OUTPUTS};
use crate::models::PhysicsError;
use crate::numerics::frequency_sweep::FrequencySweep;
use nalgebra::{Complex, DMatrix};
use std::cell::RefCell;
use std::f64::consts::PI;
use std::sync::Arc;

thread_local! {
    /// The kinematics of the last model this thread built. A fit's evaluations mostly change
    /// coefficients only (stiffnesses, damping, loads), so the next model reuses them; a model
    /// built on them is the fresh model bit for bit ([`SeatedHuman::reusing`]).
    static LAST_KINEMATICS: RefCell<Option<Arc<Kinematics>>> = const { RefCell::new(None) };
}

/// [`SeatedHuman::for_simulation`], on this thread's last kinematics where they fit the
/// parameters.
fn seated_human(p: &SeatedHumanParameters) -> Result<SeatedHuman, PhysicsError> {
    let last = LAST_KINEMATICS.with(|k| k.borrow().clone());
    // A fit reads frequencies and responses, never the modes' descriptions.
    let model = SeatedHuman::for_simulation(p, last.as_ref())?;
    LAST_KINEMATICS.with(|k| *k.borrow_mut() = Some(Arc::clone(&model.kinematics)));
    Ok(model)
}

type C64 = Complex<f64>;

/// One free parameter: bounds, scale (log or linear) and start value.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub lower: f64,
    pub upper: f64,
    pub log: bool,
    pub start: f64,
    /// The value at which the element is absent (0 kg, 0 s, gain 1, a rigid cushion at the
    /// upper stiffness bound, …): a fitted value whose 95 % interval contains it is not
    /// accepted ([`crate::calibration::intervals`]). `None` for parameters without one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub null: Option<f64>,
    /// Whether the fit of a new effect starts from a grid over this parameter's range.
    #[serde(skip)]
    pub grid: bool,
}

impl ParamSpec {
    fn new(name: &'static str, unit: &'static str, lower: f64, upper: f64, log: bool, start: f64) -> ParamSpec {
        ParamSpec { name, unit, lower, upper, log, start, null: None, grid: true }
    }
    fn null(mut self, value: f64) -> ParamSpec {
        self.null = Some(value);
        self
    }
    pub fn to_unit(&self, v: f64) -> f64 {
        if self.log {
            (v.ln() - self.lower.ln()) / (self.upper.ln() - self.lower.ln())
        } else {
            (v - self.lower) / (self.upper - self.lower)
        }
    }
    pub fn from_unit(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        if self.log {
            (self.lower.ln() + u * (self.upper.ln() - self.lower.ln())).exp()
        } else {
            self.lower + u * (self.upper - self.lower)
        }
    }
}

/// The base parameters, free in every fit (body mass, height and posture stay the
/// subject's), in their order at the head of every parameter vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseParameter {
    /// Scale of the pelvis–seat stiffnesses of Table 2 of Pankoke et al. [1].
    PelvisSeatStiffnessScale,
    /// Scale of the lumbar disc stiffnesses [1].
    LumbarDiscStiffnessScale,
    /// Damping ratio of the first vertical mode (mode 3 of Table 3 of Pankoke et al.) [1].
    DampingRatioVertical1,
    /// Damping ratio of the second vertical mode (mode 8 of Table 3 of Pankoke et al.) [1].
    DampingRatioVertical2,
}

impl BaseParameter {
    pub const ALL: [BaseParameter; 4] = [Self::PelvisSeatStiffnessScale, Self::LumbarDiscStiffnessScale, Self::DampingRatioVertical1, Self::DampingRatioVertical2];

    /// Position in a parameter vector.
    pub const fn index(self) -> usize {
        self as usize
    }

    fn spec(self) -> ParamSpec {
        match self {
            Self::PelvisSeatStiffnessScale => ParamSpec::new("pelvis_seat_stiffness_scale", "1", 0.3, 3.0, true, 1.0),
            Self::LumbarDiscStiffnessScale => ParamSpec::new("lumbar_disc_stiffness_scale", "1", 0.3, 3.0, true, 1.0),
            Self::DampingRatioVertical1 => ParamSpec::new("damping_ratio_vertical_1", "1", 0.03, 0.9, true, 0.26),
            Self::DampingRatioVertical2 => ParamSpec::new("damping_ratio_vertical_2", "1", 0.03, 0.9, true, 0.15),
        }
    }
}

/// Specifications of the base parameters in vector order ([`BaseParameter`]).
pub fn base_params() -> Vec<ParamSpec> {
    BaseParameter::ALL.iter().map(|b| b.spec()).collect()
}

/// Number of base parameters (the first entries of every parameter vector).
pub const BASE_PARAMETERS: usize = BaseParameter::ALL.len();

/// Which sensor of the measurement chain an effect of the chain sits in. Every measured
/// ratio is a response per seat acceleration, so an effect on the force channel multiplies
/// the ratios with a force in the numerator (apparent mass, spine transfer), and the same
/// effect on the acceleration channel divides every ratio (the H1 estimate is Y/(B·A)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorChannel {
    /// The load cells (seat_Fz, feet_Fz).
    Force,
    /// The seat accelerometer (seat_az).
    Acceleration,
}

impl SensorChannel {
    pub const ALL: [SensorChannel; 2] = [SensorChannel::Force, SensorChannel::Acceleration];
    pub fn name(self) -> &'static str {
        match self {
            SensorChannel::Force => "force",
            SensorChannel::Acceleration => "acceleration",
        }
    }
}

/// The effect library (see docs/calibration.md for the physics of each element).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Effect {
    /// Base model only.
    None,
    /// Dashpots in parallel with the lumbar discs (discrete, non-proportional damping).
    TissueViscoelasticity,
    /// Amplitude-dependent pelvis–seat tissue: axial force k_a·e·σ(e), σ = 1/(1 + β|e|)
    /// (softening, β > 0) or 1 + |β||e| (hardening) in the dynamic deflection e (model core:
    /// `extensions.pelvis_tissue_softening_per_m`). Nonlinear: worked in the time domain
    /// ([`tissue_law_change`]).
    AmplitudeNonlinearity,
    /// A cushion (spring k_c ∥ damper c_c, top plate of mass m_c) in series between seat
    /// pan and pelvis tissue (model core: `extensions.cushion_*`).
    SeatContactCompliance,
    /// Backrest or hand contact: a spring from torso to the seat frame.
    SupportContact,
    /// Uncancelled fixture mass m above the force plate: F_meas = F + m·a.
    MeasurementMass,
    /// Delay τ ≥ 0 of one channel of the measurement chain: factor e^(−jωτ) on its signal.
    MeasurementDelay,
    /// 2nd-order Butterworth low-pass (cut-off f_c) in one channel of the measurement chain.
    SensorFilter,
    /// Sensitivity error of one channel: its signal times g (0.8–1.25).
    MeasurementGain,
}

/// One effect of a model: the effect, and for an effect of the measurement chain the
/// channel it sits in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Applied {
    pub effect: Effect,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub channel: Option<SensorChannel>,
}

impl Applied {
    /// `effect` on `channel`; the channel is ignored for effects of the body.
    pub fn new(effect: Effect, channel: Option<SensorChannel>) -> Applied {
        let channel = if effect.channels().is_empty() { None } else { channel.or(Some(SensorChannel::Force)) };
        Applied { effect, channel }
    }
    /// A body effect (no channel) or a chain effect on the force channel.
    pub fn body_or_force(effect: Effect) -> Applied {
        Applied::new(effect, Some(SensorChannel::Force))
    }
    /// Every effect of the library on every channel it can sit in.
    pub fn library() -> Vec<Applied> {
        Effect::LIBRARY.iter().flat_map(|&e| e.on_each_channel()).collect()
    }
    /// `class` or `class@channel`.
    pub fn label(&self) -> String {
        match self.channel {
            Some(c) => format!("{}@{}", self.effect.name(), c.name()),
            None => self.effect.name().to_string(),
        }
    }
    pub fn params(&self) -> Vec<ParamSpec> {
        self.effect.params_on(self.channel.unwrap_or(SensorChannel::Force))
    }
}

impl Effect {
    pub const LIBRARY: [Effect; 8] = [
        Effect::TissueViscoelasticity,
        Effect::AmplitudeNonlinearity,
        Effect::SeatContactCompliance,
        Effect::SupportContact,
        Effect::MeasurementMass,
        Effect::MeasurementDelay,
        Effect::SensorFilter,
        Effect::MeasurementGain,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Effect::None => "none",
            Effect::TissueViscoelasticity => "tissue_viscoelasticity",
            Effect::AmplitudeNonlinearity => "amplitude_nonlinearity",
            Effect::SeatContactCompliance => "seat_contact_compliance",
            Effect::SupportContact => "support_contact",
            Effect::MeasurementMass => "measurement_mass",
            Effect::MeasurementDelay => "measurement_delay",
            Effect::SensorFilter => "sensor_filter",
            Effect::MeasurementGain => "measurement_gain",
        }
    }

    pub fn from_name(name: &str) -> Option<Effect> {
        std::iter::once(Effect::None).chain(Effect::LIBRARY).find(|e| e.name() == name)
    }

    /// True for nonlinear effects, predicted from time-domain simulations of the records.
    pub fn is_time_domain(self) -> bool {
        self == Effect::AmplitudeNonlinearity
    }

    /// True for effects of the measurement chain (corrected in the data, not the model).
    pub fn is_measurement(self) -> bool {
        matches!(self, Effect::MeasurementMass | Effect::MeasurementDelay | Effect::SensorFilter | Effect::MeasurementGain)
    }

    /// The channels the effect can sit in: none for effects of the body; a fixture mass
    /// only loads the force plate.
    pub fn channels(self) -> &'static [SensorChannel] {
        match self {
            Effect::MeasurementDelay | Effect::SensorFilter | Effect::MeasurementGain => &SensorChannel::ALL,
            Effect::MeasurementMass => &[SensorChannel::Force],
            _ => &[],
        }
    }

    /// The effect once per channel it can sit in (once, without channel, for the body's).
    pub fn on_each_channel(self) -> Vec<Applied> {
        match self.channels() {
            [] => vec![Applied { effect: self, channel: None }],
            channels => channels.iter().map(|&c| Applied { effect: self, channel: Some(c) }).collect(),
        }
    }

    /// The effect's parameters; the names of chain effects name the channel.
    pub fn params_on(self, channel: SensorChannel) -> Vec<ParamSpec> {
        let p = ParamSpec::new;
        let force = channel == SensorChannel::Force;
        match self {
            Effect::None => vec![],
            Effect::TissueViscoelasticity => vec![p("disc_damping_ns_per_m", "N·s/m", 10.0, 1.0e5, true, 1000.0).null(10.0)],
            Effect::AmplitudeNonlinearity => vec![p("pelvis_tissue_softening_per_m", "1/m", -500.0, 3000.0, false, 0.0).null(0.0)],
            Effect::SeatContactCompliance => vec![
                p("cushion_stiffness_n_per_m", "N/m", 2.0e4, 5.0e6, true, 3.0e5).null(5.0e6),
                p("cushion_damping_ns_per_m", "N·s/m", 10.0, 2.0e4, true, 500.0),
                ParamSpec { grid: false, ..p("cushion_mass_kg", "kg", 0.0, crate::models::seated_human::parameters::MAX_CUSHION_MASS_KG, false, 0.5).null(0.0) },
            ],
            Effect::SupportContact => vec![p("support_contact_n_per_m", "N/m", 100.0, 2.0e5, true, 5000.0).null(100.0)],
            Effect::MeasurementMass => vec![p("fixture_mass_kg", "kg", -10.0, 30.0, false, 0.0).null(0.0)],
            Effect::MeasurementDelay => vec![p(if force { "force_delay_s" } else { "acceleration_delay_s" }, "s", 0.0, 0.03, false, 0.002).null(0.0)],
            Effect::SensorFilter => vec![p(if force { "force_lowpass_hz" } else { "acceleration_lowpass_hz" }, "Hz", 2.0, 500.0, true, 100.0).null(500.0)],
            Effect::MeasurementGain => vec![p(if force { "force_gain" } else { "acceleration_gain" }, "1", 0.8, 1.25, true, 1.0).null(1.0)],
        }
    }
}

/// All parameters of a model with `effects`: the base's, then each effect's in order.
pub fn all_params(effects: &[Applied]) -> Vec<ParamSpec> {
    base_params().into_iter().chain(effects.iter().flat_map(|a| a.params())).collect()
}

/// Each effect with its slice of the parameter vector `values` (base first).
pub fn effect_values<'a>(effects: &'a [Applied], values: &'a [f64]) -> Vec<(Applied, &'a [f64])> {
    let mut offset = BASE_PARAMETERS;
    effects
        .iter()
        .map(|a| {
            let n = a.params().len();
            let slice = &values[offset.min(values.len())..(offset + n).min(values.len())];
            offset += n;
            (*a, slice)
        })
        .collect()
}

/// The model's prediction of the measured ratios at one frequency.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Prediction {
    /// seat_Fz/seat_az [kg].
    pub apparent_mass: C64,
    /// Seat-to-head transmissibility head_az/seat_az [1].
    pub sth: C64,
    /// Normalised spine transfer [1] (see [`QUASI_STATIC_HZ`]).
    pub spine_transfer: C64,
}

/// The measured channels a calibration compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ratio {
    ApparentMass,
    Sth,
    SpineTransfer,
}

impl Ratio {
    pub const ALL: [Ratio; 3] = [Ratio::ApparentMass, Ratio::Sth, Ratio::SpineTransfer];
    pub fn name(self) -> &'static str {
        match self {
            Ratio::ApparentMass => "apparent_mass",
            Ratio::Sth => "sth",
            Ratio::SpineTransfer => "spine_transfer",
        }
    }
    pub fn from_name(name: &str) -> Option<Ratio> {
        Ratio::ALL.into_iter().find(|r| r.name() == name)
    }
}

impl Prediction {
    pub fn get(&self, ratio: Ratio) -> C64 {
        match ratio {
            Ratio::ApparentMass => self.apparent_mass,
            Ratio::Sth => self.sth,
            Ratio::SpineTransfer => self.spine_transfer,
        }
    }
}

/// Frequency [Hz] at which the spine transfer is normalised: channel `spine_transfer` is
/// H(f) = G(f)/G(f₀) with G = L5S1_Fc/seat_az [N/(m/s²)] of the model (compression of the
/// L5/S1 disc per seat acceleration) and f₀ = 0.01 Hz. G(f₀) is the quasi-static gain (the
/// inertia carried by the disc along its axis, real within 0.1°), so H → 1 at low
/// frequency like the ISO 2631-5:2018 clause 5 transfer function.
pub const QUASI_STATIC_HZ: f64 = 0.01;

/// One measured FRF channel on the record's frequency points.
#[derive(Debug, Clone)]
pub struct Channel {
    /// `apparent_mass` [kg], `sth` [1] or `spine_transfer` [1] (see [`QUASI_STATIC_HZ`]).
    pub name: String,
    pub h: Vec<C64>,
    pub coherence: Option<Vec<f64>>,
    /// Random-error variance of h per point [unit²] (from coherence), when known.
    pub variance: Option<Vec<f64>>,
}

/// One record reduced to FRFs over its valid band.
#[derive(Debug, Clone)]
pub struct Measured {
    pub name: String,
    pub excitation_rms: Option<f64>,
    /// The measured drive of a time-series record (for time-domain predictions).
    pub time_series: Option<TimeSeriesDrive>,
    pub frequencies_hz: Vec<f64>,
    pub channels: Vec<Channel>,
    /// Per band (apparent mass, seat-to-head): what the Welch estimator of a time-series
    /// record adds to the model's exact FRF at the band frequency (leakage at lightly damped
    /// modes, averaging over the band's bins), for the parameters given to [`with_estimator_bias`];
    /// empty for FRF records and until computed.
    pub estimator_bias: Vec<(C64, C64)>,
}

impl Measured {
    /// [`TimeSeriesDrive::timing_factor`] of a time-series record at `frequency_hz`; 1 for
    /// records given as FRFs.
    pub fn timing_factor(&self, frequency_hz: f64) -> C64 {
        self.time_series.as_ref().map_or(C64::new(1.0, 0.0), |d| d.timing_factor(frequency_hz))
    }
}

/// How the body received the drive of a time-series record between the record's samples.
/// A rig's accelerometer samples a continuous, band-limited motion. A record made by an FMU
/// master that sets the input at each communication point without input derivatives
/// (fmpy's default) drove the body with each sample held over the following sample period
/// (zero-order hold); the response read at the end of that period is then half a period
/// late relative to the drive samples, and so is the whole measured FRF:
/// H_held(f) = H(f)·sinc(fT)·e^(−jπfT), plus the hold's images folded back by the
/// sampling (see `held_frf`). Recording the FMU's own input variable at the step end
/// instead (the held value, one period late) makes the response half a period early.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DriveTiming {
    /// Samples of a continuous drive (the default for every record).
    Continuous,
    /// Each sample held over the next sample period; the response paired with the sample
    /// at the end of the period: the response lags the drive samples by T/2.
    HeldResponseLags,
    /// Each sample held over the next sample period; the response paired with the held
    /// sample, stamped at the end of the period: the response leads the drive samples by T/2.
    HeldResponseLeads,
}

impl DriveTiming {
    /// The two held timings tried against the continuous one.
    pub const HELD: [DriveTiming; 2] = [DriveTiming::HeldResponseLags, DriveTiming::HeldResponseLeads];

    pub fn name(self) -> &'static str {
        match self {
            DriveTiming::Continuous => "continuous",
            DriveTiming::HeldResponseLags => "held_response_lags",
            DriveTiming::HeldResponseLeads => "held_response_leads",
        }
    }

    /// Factor on every response/drive ratio at `frequency_hz` for the sample period `period_s`.
    pub fn factor(self, period_s: f64, frequency_hz: f64) -> C64 {
        let x = PI * frequency_hz * period_s;
        let sinc = if x == 0.0 { 1.0 } else { x.sin() / x };
        match self {
            DriveTiming::Continuous => C64::new(1.0, 0.0),
            DriveTiming::HeldResponseLags => C64::from_polar(sinc, -x),
            DriveTiming::HeldResponseLeads => C64::from_polar(sinc, x),
        }
    }
}

/// What a time-domain prediction of a record needs: the measured seat acceleration and the
/// estimator settings and band bins of its measured FRFs.
#[derive(Debug, Clone)]
pub struct TimeSeriesDrive {
    /// Sample period of the record as measured [s] (before any decimation).
    pub record_period_s: f64,
    /// How the drive reached the body between the record's samples.
    pub timing: DriveTiming,
    pub sample_rate_hz: f64,
    pub seat_az: Vec<f64>,
    /// Welch segment length of the measured H1.
    pub nperseg: usize,
    /// Per channel name (`apparent_mass`, `sth`): the H1 bins averaged into each kept band.
    pub band_bins: Vec<(String, Vec<Vec<usize>>)>,
}

impl TimeSeriesDrive {
    /// The drive of a record sampled at `sample_rate_hz`, measured FRFs up to `f_top_hz`.
    /// Records sampled faster than needed are decimated for the simulations (by a power of
    /// two D, keeping f_s/D ≥ max(128 Hz, 5·f_top) and segments of ≥ 64 samples), after an
    /// FFT low-pass at 0.4·f_s/D: the H1 bins stay the same frequencies (segment nperseg/D),
    /// and a 1 kHz record costs what a 128 Hz one does.
    pub fn new(seat_az: &[f64], sample_rate_hz: f64, nperseg: usize, band_bins: Vec<(String, Vec<Vec<usize>>)>, f_top_hz: f64) -> TimeSeriesDrive {
        let (record_period_s, timing) = (1.0 / sample_rate_hz, DriveTiming::Continuous);
        let mut factor = 1usize;
        while nperseg % (2 * factor) == 0 && nperseg / (2 * factor) >= 64 && sample_rate_hz / (2 * factor) as f64 >= (5.0 * f_top_hz).max(128.0) {
            factor *= 2;
        }
        if factor == 1 {
            return TimeSeriesDrive { record_period_s, timing, sample_rate_hz, seat_az: seat_az.to_vec(), nperseg, band_bins };
        }
        use rustfft::FftPlanner;
        let n = seat_az.len();
        let mut x: Vec<C64> = seat_az.iter().map(|v| C64::new(*v, 0.0)).collect();
        let mut planner = FftPlanner::<f64>::new();
        planner.plan_fft_forward(n).process(&mut x);
        let cut = 0.4 * sample_rate_hz / factor as f64;
        for k in 1..n {
            if k.min(n - k) as f64 * sample_rate_hz / n as f64 > cut {
                x[k] = C64::new(0.0, 0.0);
            }
        }
        planner.plan_fft_inverse(n).process(&mut x);
        let seat_az = x.iter().step_by(factor).map(|v| v.re / n as f64).collect();
        TimeSeriesDrive { record_period_s, timing, sample_rate_hz: sample_rate_hz / factor as f64, seat_az, nperseg: nperseg / factor, band_bins }
    }

    /// [`DriveTiming::factor`] of this record at `frequency_hz`.
    pub fn timing_factor(&self, frequency_hz: f64) -> C64 {
        self.timing.factor(self.record_period_s, frequency_hz)
    }
}

/// Largest sub-step of the time-domain predictions [s]: the tissue force is then within
/// 1e-3 (relative rms) of its converged value at 2 m/s² (tests/pelvis_tissue.rs).
pub const TIME_DOMAIN_SUBSTEP_S: f64 = 4.0e-3;

/// Physical parameter vector: base parameters followed by the effect's.
pub fn subject_parameters(base: &SeatedHumanParameters, values: &[f64]) -> SeatedHumanParameters {
    let mut p = base.clone();
    let d = SeatedHumanParameters::default();
    let v = |b: BaseParameter| values[b.index()];
    let (pelvis, disc) = (v(BaseParameter::PelvisSeatStiffnessScale), v(BaseParameter::LumbarDiscStiffnessScale));
    p.stiffness.pelvis_seat_axial_n_per_m = d.stiffness.pelvis_seat_axial_n_per_m * pelvis;
    p.stiffness.pelvis_seat_perpendicular_n_per_m = d.stiffness.pelvis_seat_perpendicular_n_per_m * pelvis;
    p.stiffness.pelvis_seat_torsional_nm_per_rad = d.stiffness.pelvis_seat_torsional_nm_per_rad * pelvis;
    p.stiffness.lumbar_disc_axial_n_per_m = d.stiffness.lumbar_disc_axial_n_per_m * disc;
    p.stiffness.lumbar_disc_perpendicular_n_per_m = d.stiffness.lumbar_disc_perpendicular_n_per_m * disc;
    p.damping.table3[2] = v(BaseParameter::DampingRatioVertical1);
    p.damping.table3[7] = v(BaseParameter::DampingRatioVertical2);
    p
}

/// The subject's model parameters with the body/support effects applied as the model
/// core's elements (measurement effects are outside the model core).
pub fn core_parameters(subject: &SeatedHumanParameters, effects: &[Applied], values: &[f64]) -> SeatedHumanParameters {
    let mut p = subject_parameters(subject, values);
    for (applied, v) in effect_values(effects, values) {
        match applied.effect {
            Effect::TissueViscoelasticity => p.extensions.disc_damping_ns_per_m = v[0],
            Effect::AmplitudeNonlinearity => p.extensions.pelvis_tissue_softening_per_m = v[0],
            Effect::SupportContact => p.extensions.support_contact_n_per_m = v[0],
            Effect::SeatContactCompliance => {
                p.extensions.cushion_stiffness_n_per_m = v[0];
                p.extensions.cushion_damping_ns_per_m = v[1];
                p.extensions.cushion_mass_kg = v[2];
            }
            _ => {}
        }
    }
    p
}

/// The measurement chain of a model: what its effects do to the measured signals.
#[derive(Debug, Clone, Default)]
pub struct MeasurementChain {
    /// Uncancelled fixture mass on the force plate [kg].
    pub fixture_mass_kg: f64,
    /// (effect, parameter) on the force channel, resp. the seat accelerometer, in order.
    pub force: Vec<(Effect, f64)>,
    pub acceleration: Vec<(Effect, f64)>,
}

impl MeasurementChain {
    pub fn new(effects: &[Applied], values: &[f64]) -> MeasurementChain {
        let mut chain = MeasurementChain::default();
        for (applied, v) in effect_values(effects, values) {
            match (applied.effect, applied.channel) {
                (Effect::MeasurementMass, _) => chain.fixture_mass_kg += v[0],
                (e, Some(SensorChannel::Acceleration)) if e.is_measurement() => chain.acceleration.push((e, v[0])),
                (e, _) if e.is_measurement() => chain.force.push((e, v[0])),
                _ => {}
            }
        }
        chain
    }

    /// Transfer factor of one channel's sensor at `frequency_hz`: e^(−jωτ) for a delay,
    /// the 2nd-order Butterworth B(jω) for a low-pass, g for a gain.
    fn factor(elements: &[(Effect, f64)], frequency_hz: f64) -> C64 {
        let w = 2.0 * PI * frequency_hz;
        elements.iter().fold(C64::new(1.0, 0.0), |acc, &(effect, v)| {
            acc * match effect {
                Effect::MeasurementDelay => C64::from_polar(1.0, -w * v),
                Effect::SensorFilter => {
                    let (wc, s) = (2.0 * PI * v, C64::new(0.0, w));
                    C64::new(wc * wc, 0.0) / (s * s + s * (2f64.sqrt() * wc) + wc * wc)
                }
                Effect::MeasurementGain => C64::new(v, 0.0),
                _ => C64::new(1.0, 0.0),
            }
        })
    }

    /// Transfer factor of the load cell's chain at `frequency_hz`.
    pub fn force_factor(&self, frequency_hz: f64) -> C64 {
        Self::factor(&self.force, frequency_hz)
    }

    /// Transfer factor of the seat accelerometer's chain at `frequency_hz`.
    pub fn acceleration_factor(&self, frequency_hz: f64) -> C64 {
        Self::factor(&self.acceleration, frequency_hz)
    }

    /// Static factor of the load cell (its gains): the preload it reports is the true one
    /// times this.
    pub fn force_gain(&self) -> f64 {
        self.force.iter().filter(|(e, _)| *e == Effect::MeasurementGain).map(|(_, g)| g).product()
    }

    /// Factor on a ratio of a force to the seat acceleration: force sensor over accelerometer.
    pub fn force_ratio(&self, frequency_hz: f64) -> C64 {
        Self::factor(&self.force, frequency_hz) / Self::factor(&self.acceleration, frequency_hz)
    }

    /// Factor on a ratio of another accelerometer (head) to the seat's.
    pub fn acceleration_ratio(&self, frequency_hz: f64) -> C64 {
        C64::new(1.0, 0.0) / Self::factor(&self.acceleration, frequency_hz)
    }

    /// The measured prediction from the body's: the fixture mass adds to the apparent mass
    /// before the force sensor; the spine transfer is normalised by its own quasi-static
    /// value, so a gain cancels in it.
    pub fn apply(&self, frequency_hz: f64, body: Prediction) -> Prediction {
        let force = self.force_ratio(frequency_hz);
        Prediction {
            apparent_mass: (body.apparent_mass + self.fixture_mass_kg) * force,
            sth: body.sth * self.acceleration_ratio(frequency_hz),
            spine_transfer: body.spine_transfer * force / self.force_ratio(QUASI_STATIC_HZ),
        }
    }
}

/// Solve A X = B for complex square A (Gaussian elimination with partial pivoting).
fn solve(mut a: Vec<C64>, n: usize, mut b: Vec<C64>, k: usize) -> Option<Vec<C64>> {
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i * n + col].norm_sqr().total_cmp(&a[j * n + col].norm_sqr()))?;
        if a[piv * n + col].norm_sqr() == 0.0 {
            return None;
        }
        if piv != col {
            for c in 0..n {
                a.swap(piv * n + c, col * n + c);
            }
            for c in 0..k {
                b.swap(piv * k + c, col * k + c);
            }
        }
        let inv = C64::new(1.0, 0.0) / a[col * n + col];
        for row in col + 1..n {
            let f = a[row * n + col] * inv;
            if f.norm_sqr() == 0.0 {
                continue;
            }
            // row -= f · pivot row, over slices (no index arithmetic in the inner loop)
            let (above, below) = a.split_at_mut(row * n);
            for (target, v) in below[col..n].iter_mut().zip(&above[col * n + col..col * n + n]) {
                *target -= f * v;
            }
            let (above, below) = b.split_at_mut(row * k);
            for (target, v) in below[..k].iter_mut().zip(&above[col * k..col * k + k]) {
                *target -= f * v;
            }
        }
    }
    for col in (0..n).rev() {
        for c in 0..k {
            let mut s = b[col * k + c];
            for j in col + 1..n {
                s -= a[col * n + j] * b[j * k + c];
            }
            b[col * k + c] = s / a[col * n + col];
        }
    }
    Some(b)
}

/// FRF of the listed outputs to the listed inputs at `frequencies_hz`, equal to
/// `StateSpace::frequency_response` at a fraction of its cost: from
/// [`SWEEP_FROM_FREQUENCIES`] frequencies on by one Hessenberg reduction of the state
/// matrix ([`FrequencySweep`]), below that by [`second_order_frf`].
pub fn fast_frf(model: &SeatedHuman, outputs: &[usize], inputs: &[usize], frequencies_hz: &[f64]) -> Option<Vec<DMatrix<C64>>> {
    if frequencies_hz.len() < SWEEP_FROM_FREQUENCIES {
        return second_order_frf(model, outputs, inputs, frequencies_hz);
    }
    FrequencySweep::new(&model.linear.state_space, outputs, inputs).ok()?.responses(frequencies_hz).ok()
}

/// From how many frequencies on [`fast_frf`] reduces the state matrix once instead of
/// solving the second-order system per frequency (the two cost the same near this count on
/// the 28-DOF model: `calibration_frf/…` in `benches/step.rs`).
pub const SWEEP_FROM_FREQUENCIES: usize = 48;

/// FRF of the listed outputs to the listed inputs, using the second-order structure of the
/// state space (x = [y; ẏ; e], e the extra states: floor displacement/velocity, cushion
/// deflection): the few extra states are eliminated exactly per frequency,
/// e = (jωI − A_ee)⁻¹ ((A_ey + jω A_eẏ) y + B_e u), and what remains is
/// (−ω² I − A₂₁ − jω A₂₂ − A₂ₑ Z_y) y = (B₂ + A₂ₑ Z_u) u. Equal to
/// `StateSpace::frequency_response`, at a fraction of the cost for a few frequencies.
pub fn second_order_frf(model: &SeatedHuman, outputs: &[usize], inputs: &[usize], frequencies_hz: &[f64]) -> Option<Vec<DMatrix<C64>>> {
    let ss = &model.linear.state_space;
    let n = model.linear.mass.nrows();
    let nx = ss.a.nrows();
    let ne = nx - 2 * n;
    let k = inputs.len();
    let zero = C64::new(0.0, 0.0);
    let mut result = Vec::with_capacity(frequencies_hz.len());
    for &f in frequencies_hz {
        let w = 2.0 * PI * f;
        // Z = (jωI − A_ee)⁻¹ [A_ey + jω A_eẏ | B_e]: ne × (n + k).
        let z = if ne > 0 {
            let mut ae = vec![zero; ne * ne];
            for i in 0..ne {
                for j in 0..ne {
                    ae[i * ne + j] = C64::new(-ss.a[(2 * n + i, 2 * n + j)], 0.0);
                }
                ae[i * ne + i].im += w;
            }
            let mut rhs = vec![zero; ne * (n + k)];
            for i in 0..ne {
                for j in 0..n {
                    rhs[i * (n + k) + j] = C64::new(ss.a[(2 * n + i, j)], w * ss.a[(2 * n + i, n + j)]);
                }
                for (c, &inp) in inputs.iter().enumerate() {
                    rhs[i * (n + k) + n + c] = C64::new(ss.b[(2 * n + i, inp)], 0.0);
                }
            }
            solve(ae, ne, rhs, n + k)?
        } else {
            Vec::new()
        };
        let mut a = vec![zero; n * n];
        let mut b = vec![zero; n * k];
        for i in 0..n {
            for j in 0..n {
                a[i * n + j] = C64::new(-ss.a[(n + i, j)], -w * ss.a[(n + i, n + j)]);
            }
            a[i * n + i].re -= w * w;
            for (c, &inp) in inputs.iter().enumerate() {
                b[i * k + c] = C64::new(ss.b[(n + i, inp)], 0.0);
            }
            for e in 0..ne {
                let a2e = ss.a[(n + i, 2 * n + e)];
                if a2e != 0.0 {
                    for j in 0..n {
                        a[i * n + j] -= z[e * (n + k) + j] * a2e;
                    }
                    for c in 0..k {
                        b[i * k + c] += z[e * (n + k) + n + c] * a2e;
                    }
                }
            }
        }
        let y = solve(a, n, b, k)?;
        let mut xe = vec![zero; ne * k];
        for e in 0..ne {
            for c in 0..k {
                let mut v = z[e * (n + k) + n + c];
                for j in 0..n {
                    v += z[e * (n + k) + j] * y[j * k + c];
                }
                xe[e * k + c] = v;
            }
        }
        let jw = C64::new(0.0, w);
        let mut h = DMatrix::from_element(outputs.len(), k, zero);
        for (r, &out) in outputs.iter().enumerate() {
            for c in 0..k {
                let mut s = C64::new(ss.d[(out, inputs[c])], 0.0);
                for i in 0..n {
                    s += (ss.c[(out, i)] + jw * ss.c[(out, n + i)]) * y[i * k + c];
                }
                for i in 0..ne {
                    s += ss.c[(out, 2 * n + i)] * xe[i * k + c];
                }
                h[(r, c)] = s;
            }
        }
        result.push(h);
    }
    Some(result)
}

/// Predictions on the record's frequencies (see [`Prediction`]).
fn predict_core(p: &SeatedHumanParameters, freqs: &[f64]) -> Option<Vec<Prediction>> {
    let model = seated_human(p).ok()?;
    let ss = &model.linear.state_space;
    let fz = ss.output_index("seat_Fz").ok()?;
    let hz = ss.output_index("head_az").ok()?;
    let l5 = ss.output_index("L5S1_Fc").ok()?;
    let sz = ss.input_index("seat_az").ok()?;
    // The first point is the quasi-static reference of the spine transfer.
    let all: Vec<f64> = std::iter::once(QUASI_STATIC_HZ).chain(freqs.iter().copied()).collect();
    let h = fast_frf(&model, &[fz, hz, l5], &[sz], &all)?;
    let g0 = h[0][(2, 0)];
    if g0.norm() == 0.0 {
        return None;
    }
    Some(h[1..].iter().map(|h| Prediction { apparent_mass: h[(0, 0)], sth: h[(1, 0)], spine_transfer: h[(2, 0)] / g0 }).collect())
}

/// Time-domain change of a record's FRFs by the pelvis tissue law: the model with and
/// without the law, both driven by the record's measured seat acceleration (first-order
/// hold, sub-steps ≤ [`TIME_DOMAIN_SUBSTEP_S`]) and both through the measurement's own H1
/// estimator and band averages; per band (Δ apparent mass, Δ seat-to-head). Taking the
/// difference keeps the exact linear FRF as the base, so the candidate is nested in the
/// base model (β = 0 gives it exactly) and estimator bias and start transient cancel.
pub fn tissue_law_change(p: &SeatedHumanParameters, drive: &TimeSeriesDrive) -> Option<Vec<(C64, C64)>> {
    let nonlinear = seated_human(p).ok()?;
    let mut linear = nonlinear.clone();
    linear.pelvis_tissue.softening_per_m = 0.0;
    let outputs = [OUTPUTS.iter().position(|n| *n == "seat_Fz")?, OUTPUTS.iter().position(|n| *n == "head_az")?];
    let fs = drive.sample_rate_hz;
    let y_nl = nonlinear.vertical_seat_response(&drive.seat_az, fs, &outputs, TIME_DOMAIN_SUBSTEP_S).ok()?;
    let y_lin = linear.vertical_seat_response(&drive.seat_az, fs, &outputs, TIME_DOMAIN_SUBSTEP_S).ok()?;
    let bands = drive.band_bins.first()?.1.len();
    let mut change = vec![(C64::new(0.0, 0.0), C64::new(0.0, 0.0)); bands];
    for (name, bins) in &drive.band_bins {
        let c = if name == "sth" { 1 } else { 0 };
        let nl = welch::h1(&drive.seat_az, &y_nl[c], fs, drive.nperseg).ok()?;
        let lin = welch::h1(&drive.seat_az, &y_lin[c], fs, drive.nperseg).ok()?;
        for (b, bins) in bins.iter().enumerate() {
            if bins.is_empty() {
                continue;
            }
            let d = bins.iter().map(|&k| nl.h[k] - lin.h[k]).sum::<C64>() / bins.len() as f64;
            if c == 0 {
                change[b].0 = d;
            } else {
                change[b].1 = d;
            }
        }
    }
    Some(change)
}

/// RMS of the dynamic axial deflection of the pelvis–seat tissue [m] in a record, from the
/// model at small amplitude driven by the record's seat acceleration: the scale on which the
/// tissue law acts (start values of its fit).
pub fn pelvis_deflection_rms_m(p: &SeatedHumanParameters, drive: &TimeSeriesDrive) -> Option<f64> {
    let mut linear = p.clone();
    linear.extensions.pelvis_tissue_softening_per_m = 0.0;
    let e = seated_human(&linear).ok()?.pelvis_tissue_deflection_m(&drive.seat_az, drive.sample_rate_hz, TIME_DOMAIN_SUBSTEP_S).ok()?;
    Some((e.iter().map(|v| v * v).sum::<f64>() / e.len().max(1) as f64).sqrt())
}

/// Images of the hold summed on each side by [`held_frf`]: the k-th image's term falls
/// at least as 1/k² (sinc times an FRF falling at least as 1/f). Against the FMU's own held
/// records at 256 Hz (tests/calibration_fmu_postures.rs) the mean scaled deviation of the
/// model from the H1 is 0.40 with 2 images, 0.17 with 8 (the estimator's error is 1).
const HOLD_IMAGES: i32 = 4;

/// Every how many frequencies the hold's images are evaluated (see [`held_frf`]).
const IMAGE_GRID: usize = 16;

/// The sampled FRF of `outputs` to input `input` at `frequencies_hz` for the record's drive
/// timing: the continuous FRF for a continuous drive; for a held drive the exact FRF of the
/// sampled system, Σₖ H(f + k/T)·sinc((f + k/T)T)·e^(−jπ(f + k/T)T) (the hold's images
/// folded back by the sampling, k = −[`HOLD_IMAGES`]..[`HOLD_IMAGES`]), times e^(j2πfT)
/// when the response is paired with the held sample.
fn held_frf(model: &SeatedHuman, outputs: &[usize], input: usize, frequencies_hz: &[f64], drive: &TimeSeriesDrive) -> Option<Vec<Vec<C64>>> {
    let column = |h: Vec<DMatrix<C64>>| -> Vec<Vec<C64>> { h.iter().map(|m| m.column(0).iter().copied().collect()).collect() };
    if drive.timing == DriveTiming::Continuous {
        return Some(column(fast_frf(model, outputs, &[input], frequencies_hz)?));
    }
    if frequencies_hz.is_empty() {
        return Some(Vec::new());
    }
    let period = drive.record_period_s;
    // The images lie at |f| ≥ 1/T − f, far above the modes: smooth in f, evaluated on every
    // IMAGE_GRID-th frequency and the last, and interpolated linearly between. All
    // frequencies, the images' after the record's own, go through one FRF evaluation.
    let last = frequencies_hz.len() - 1;
    let coarse: Vec<usize> = (0..last).step_by(IMAGE_GRID).chain([last]).collect();
    let images = (-HOLD_IMAGES..=HOLD_IMAGES).filter(|&k| k != 0);
    let image_frequencies = images.flat_map(|k| coarse.iter().map(move |&i| frequencies_hz[i] + k as f64 / period));
    let all: Vec<f64> = frequencies_hz.iter().copied().chain(image_frequencies).collect();
    let lag = DriveTiming::HeldResponseLags;
    let weighted: Vec<Vec<C64>> =
        column(fast_frf(model, outputs, &[input], &all)?).into_iter().zip(&all).map(|(h, &f)| h.iter().map(|v| v * lag.factor(period, f)).collect()).collect();
    let (mut sum, image_values) = (weighted[..frequencies_hz.len()].to_vec(), &weighted[frequencies_hz.len()..]);
    for h in image_values.chunks(coarse.len()) {
        for (i, total) in sum.iter_mut().enumerate() {
            let w = (i / IMAGE_GRID).min(coarse.len().saturating_sub(2));
            let (a, b) = (coarse[w], coarse[(w + 1).min(coarse.len() - 1)]);
            let t = if b > a { (frequencies_hz[i] - frequencies_hz[a]) / (frequencies_hz[b] - frequencies_hz[a]) } else { 0.0 };
            let next = &h[(w + 1).min(coarse.len() - 1)];
            for (o, v) in total.iter_mut().enumerate() {
                *v += h[w][o] * (1.0 - t) + next[o] * t;
            }
        }
    }
    if drive.timing == DriveTiming::HeldResponseLeads {
        for (total, f) in sum.iter_mut().zip(frequencies_hz) {
            let advance = C64::from_polar(1.0, 2.0 * PI * f * period);
            total.iter_mut().for_each(|t| *t *= advance);
        }
    }
    Some(sum)
}

/// Upper end of the model FRF evaluated for the estimator's view: above the highest
/// analysed bin by this share of it plus 1 Hz (what leaks into the bins through the Hann
/// window's side lobes beyond that is below 1e-5).
const ESTIMATOR_VIEW_MARGIN: (f64, f64) = (0.25, 1.0);

/// The bands of a time-series record as the record's own estimator sees the model `p`:
/// the model's steady-state response to the measured seat acceleration, Y = H·X per bin of
/// the whole record (its periodic extension: no start transient), through the same Welch
/// H1 (segments, window, overlap) and band averages as the measurement. Per band
/// (apparent mass, seat-to-head).
pub fn estimator_view(p: &SeatedHumanParameters, drive: &TimeSeriesDrive) -> Option<Vec<(C64, C64)>> {
    use rustfft::FftPlanner;
    let model = seated_human(p).ok()?;
    let ss = &model.linear.state_space;
    let outputs = [ss.output_index("seat_Fz").ok()?, ss.output_index("head_az").ok()?];
    let sz = ss.input_index("seat_az").ok()?;
    let (fs, n) = (drive.sample_rate_hz, drive.seat_az.len());
    let top_bin = drive.band_bins.iter().flat_map(|(_, b)| b.iter().flatten()).copied().max()?;
    let f_top = top_bin as f64 * fs / drive.nperseg as f64;
    let f_limit = (f_top * (1.0 + ESTIMATOR_VIEW_MARGIN.0) + ESTIMATOR_VIEW_MARGIN.1).min(0.5 * fs);
    let bins: Vec<usize> = (1..n.div_ceil(2)).take_while(|&k| k as f64 * fs / n as f64 <= f_limit).collect();
    let freqs: Vec<f64> = bins.iter().map(|&k| k as f64 * fs / n as f64).collect();
    let h = held_frf(&model, &outputs, sz, &freqs, drive)?;
    let mut planner = FftPlanner::<f64>::new();
    let mut x: Vec<C64> = drive.seat_az.iter().map(|v| C64::new(*v, 0.0)).collect();
    planner.plan_fft_forward(n).process(&mut x);
    let inverse = planner.plan_fft_inverse(n);
    let mut view = vec![(C64::default(), C64::default()); drive.band_bins.first()?.1.len()];
    for (name, band_bins) in &drive.band_bins {
        let c = usize::from(name == "sth");
        let mut y = vec![C64::default(); n];
        for (j, &k) in bins.iter().enumerate() {
            y[k] = h[j][c] * x[k];
            y[n - k] = y[k].conj();
        }
        inverse.process(&mut y);
        let y: Vec<f64> = y.iter().map(|v| v.re / n as f64).collect();
        let est = welch::h1(&drive.seat_az, &y, fs, drive.nperseg).ok()?;
        for (b, band) in band_bins.iter().enumerate().filter(|(_, band)| !band.is_empty()) {
            let mean = band.iter().map(|&k| est.h[k]).sum::<C64>() / band.len() as f64;
            if c == 0 {
                view[b].0 = mean;
            } else {
                view[b].1 = mean;
            }
        }
    }
    Some(view)
}

/// The records with their [`Measured::estimator_bias`] for the model of `subject`,
/// `effect`, `values` (its linear part: the nonlinear tissue law's own change is worked
/// through the estimator by [`tissue_law_change`]). Records run in parallel.
pub fn with_estimator_bias(subject: &SeatedHumanParameters, effects: &[Applied], values: &[f64], records: &[Measured]) -> Option<Vec<Measured>> {
    let mut core = core_parameters(subject, effects, values);
    core.extensions.pelvis_tissue_softening_per_m = 0.0;
    let core = &core;
    let biases: Vec<Option<Vec<(C64, C64)>>> = std::thread::scope(|scope| {
        let handles: Vec<_> = records
            .iter()
            .map(|r| {
                scope.spawn(move || {
                    let Some(drive) = &r.time_series else { return Some(Vec::new()) };
                    let view = estimator_view(core, drive)?;
                    let exact = predict_core(core, &r.frequencies_hz)?;
                    let timed = exact.iter().zip(&r.frequencies_hz).map(|(e, &f)| {
                        let k = drive.timing_factor(f);
                        (e.apparent_mass * k, e.sth * k)
                    });
                    Some(view.iter().zip(timed).map(|(v, e)| (v.0 - e.0, v.1 - e.1)).collect())
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().ok().flatten()).collect()
    });
    records.iter().zip(biases).map(|(r, b)| Some(Measured { estimator_bias: b?, ..r.clone() })).collect()
}

/// Predictions per record and frequency point of the model with `effects` and parameter
/// vector `values` (base first, see [`all_params`]): the body's FRFs as each record's
/// estimator sees them (drive timing, estimator bias, the tissue law's time-domain change),
/// then the measurement chain ([`MeasurementChain::apply`]).
pub fn predict(subject: &SeatedHumanParameters, effects: &[Applied], values: &[f64], records: &[Measured]) -> Option<Vec<Vec<Prediction>>> {
    let core = core_parameters(subject, effects, values);
    let mut cache = BODY_FRF_CACHE.with(|c| c.borrow_mut().take()).filter(|(p, _)| *p == core).map_or_else(Vec::new, |(_, v)| v);
    body_frfs_into(&core, records, &mut cache)?;
    let mut out = Vec::with_capacity(records.len());
    for r in records {
        let pred = cache.iter().find(|(f, _)| *f == r.frequencies_hz).map(|(_, v)| v.clone())?;
        let bias = |i: usize| r.estimator_bias.get(i).copied().unwrap_or_default();
        out.push(
            pred.into_iter()
                .zip(&r.frequencies_hz)
                .enumerate()
                .map(|(i, (p, &f))| {
                    let k = r.timing_factor(f);
                    Prediction { apparent_mass: p.apparent_mass * k + bias(i).0, sth: p.sth * k + bias(i).1, spine_transfer: p.spine_transfer * k }
                })
                .collect::<Vec<_>>(),
        );
    }
    BODY_FRF_CACHE.with(|c| *c.borrow_mut() = Some((core.clone(), cache)));
    if core.extensions.pelvis_tissue_softening_per_m != 0.0 {
        add_tissue_law_change(&core, records, &mut out)?;
    }
    let chain = MeasurementChain::new(effects, values);
    for (pred, r) in out.iter_mut().zip(records) {
        for (p, &f) in pred.iter_mut().zip(&r.frequencies_hz) {
            *p = chain.apply(f, *p);
        }
    }
    Some(out)
}

/// Fill `cache` with the body's FRFs on every record's frequency list it lacks: one model
/// build and one FRF evaluation on the union of the missing lists (records of one rig
/// share most of their bands), each list then taken from it.
fn body_frfs_into(core: &SeatedHumanParameters, records: &[Measured], cache: &mut Vec<(Vec<f64>, Vec<Prediction>)>) -> Option<()> {
    let mut missing: Vec<&[f64]> = Vec::new();
    for r in records {
        let list = r.frequencies_hz.as_slice();
        if !cache.iter().any(|(f, _)| f == list) && !missing.contains(&list) {
            missing.push(list);
        }
    }
    if missing.is_empty() {
        return Some(());
    }
    let mut union: Vec<f64> = missing.iter().flat_map(|l| l.iter().copied()).collect();
    union.sort_by(f64::total_cmp);
    union.dedup();
    let all = predict_core(core, &union)?;
    for list in missing {
        let picked = list.iter().map(|f| union.binary_search_by(|u| u.total_cmp(f)).ok().map(|i| all[i])).collect::<Option<Vec<_>>>()?;
        cache.push((list.to_vec(), picked));
    }
    Some(())
}

thread_local! {
    /// The body's exact FRFs of the last prediction on this thread: (model core parameters,
    /// per frequency list). The Jacobian columns of the measurement chain's parameters leave
    /// the body unchanged and reuse them instead of building and solving the model again.
    static BODY_FRF_CACHE: std::cell::RefCell<Option<(SeatedHumanParameters, Vec<(Vec<f64>, Vec<Prediction>)>)>> = const { std::cell::RefCell::new(None) };

    /// The last tissue-law change computed on this thread: (core parameters, record
    /// names and drive fingerprints, change per record). A fit's Jacobian columns of the measurement
    /// chain's parameters leave the body unchanged and reuse it instead of simulating again.
    static TISSUE_LAW_CACHE: std::cell::RefCell<Option<(SeatedHumanParameters, Vec<(String, u64)>, Vec<Vec<(C64, C64)>>)>> = const { std::cell::RefCell::new(None) };
}

/// A hash of a record's drive samples and estimator settings (the cache key of its tissue-law change).
fn drive_fingerprint(drive: &TimeSeriesDrive) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    drive.seat_az.iter().for_each(|v| v.to_bits().hash(&mut h));
    (drive.nperseg, drive.sample_rate_hz.to_bits(), &drive.band_bins).hash(&mut h);
    h.finish()
}

/// Add the time-domain change of the nonlinear tissue law per record ([`tissue_law_change`];
/// records given as FRFs carry no drive: for them the small-amplitude model stands).
/// Records run in parallel.
fn add_tissue_law_change(core: &SeatedHumanParameters, records: &[Measured], out: &mut [Vec<Prediction>]) -> Option<()> {
    let key: Vec<(String, u64)> = records.iter().map(|r| (r.name.clone(), r.time_series.as_ref().map_or(0, drive_fingerprint))).collect();
    let cached = TISSUE_LAW_CACHE.with(|c| c.borrow().as_ref().filter(|(p, k, _)| p == core && *k == key).map(|(_, _, v)| v.clone()));
    let changes = match cached {
        Some(v) => v,
        None => {
            let computed: Vec<Option<Vec<(C64, C64)>>> = std::thread::scope(|scope| {
                let handles: Vec<_> = records.iter().map(|r| r.time_series.as_ref().map(|d| scope.spawn(|| tissue_law_change(core, d)))).collect();
                handles.into_iter().map(|h| match h {
                    None => Some(Vec::new()),
                    Some(h) => h.join().ok().flatten(),
                }).collect()
            });
            let v: Vec<Vec<(C64, C64)>> = computed.into_iter().collect::<Option<_>>()?;
            TISSUE_LAW_CACHE.with(|c| *c.borrow_mut() = Some((core.clone(), key, v.clone())));
            v
        }
    };
    for ((pred, change), r) in out.iter_mut().zip(changes).zip(records) {
        for ((p, (d_am, d_sth)), &f) in pred.iter_mut().zip(change).zip(&r.frequencies_hz) {
            let k = r.timing_factor(f);
            p.apparent_mass += d_am * k;
            p.sth += d_sth * k;
        }
    }
    Some(())
}

/// Subject parameters from the dataset's subject.
pub fn subject_model(mass_kg: f64, height_m: f64, posture: &str, feet_on_seat: bool) -> Result<SeatedHumanParameters, super::CalibrationError> {
    let posture = Posture::from_name(posture).ok_or_else(|| super::CalibrationError::UnknownPosture(posture.to_string()))?;
    let p = SeatedHumanParameters { body_mass_kg: mass_kg, body_height_m: height_m, posture, feet_on_seat, ..Default::default() };
    p.validate().map_err(|e| super::CalibrationError::Subject(e.to_string()))?;
    Ok(p)
}
