//! Validity warnings (SPEC 3.6, 11): a scaled distance outside the range of Sadovskiy's,
//! the Kingery-Bulmash or Dewey's fits, a supersonic peak wind, or a Kingery-Bulmash
//! impulse that needs the linear decay, each reported once per run. Both the flight
//! ([`super::Simulation`]) and the loads alone ([`super::loads::LoadsRun`]) keep one.

use super::blast::{DeweyParams, DEWEY_MACH_SPEED, DEWEY_RANGE, SADOVSKIY_RANGE};
use super::dynamics::{Mode, Model};
use super::kingery_bulmash::{self as kb, Quantity};
use super::params::{BlastModel, Parameters, WindModel};
use super::sphere::Phase;
use super::vehicle::SPHERE_NAMES;
use nalgebra::Vector3;

/// Validity findings (SPEC 3.6), each reported once.
const WARN_SADOVSKIY: u16 = 1;
const WARN_DEWEY: u16 = 2;
const WARN_MACH: u16 = 4;
/// One per Kingery-Bulmash quantity (8 << its index).
const WARN_KB: u16 = 8;
const WARN_KB_ALL: u16 = 0b1111_1000;
const WARN_LINEAR: u16 = 256;

/// The warnings given so far and those not yet handed out.
#[derive(Debug, Clone)]
pub struct Validity {
    /// The findings reported (flags); serialized with the run.
    pub(crate) warned: u16,
    /// Warnings not yet handed out; serialized with the run.
    pub(crate) pending: Vec<String>,
    /// The smallest scaled distance whose peak wind was found subsonic (a cache, not
    /// serialized: Dewey's peak wind falls with the distance, so no sphere farther out
    /// needs the fit again).
    subsonic_from: f64,
    /// The scaled distances that can raise no warning not yet given (a cache, not
    /// serialized; empty until the first check): within the range of every fit that has
    /// not warned, and, until the Mach warning, no nearer than `subsonic_from`.
    quiet_range: (f64, f64),
}

impl Validity {
    /// No finding yet; `notes` are handed out with the first warnings.
    pub fn new(notes: Vec<String>) -> Validity {
        Validity::restored(0, notes)
    }

    /// The findings of a serialized run (the caches start empty).
    pub fn restored(warned: u16, pending: Vec<String>) -> Validity {
        Validity { warned, pending, subsonic_from: f64::INFINITY, quiet_range: (f64::INFINITY, f64::NEG_INFINITY) }
    }

    /// Warnings not yet handed out; each is produced once per run.
    pub fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.pending)
    }

    /// A warning of the run's own (it keeps track of giving it once).
    pub fn note(&mut self, text: String) {
        self.pending.push(text);
    }

    fn warn(&mut self, flag: u16, text: impl FnOnce() -> String) {
        if self.warned & flag == 0 {
            self.warned |= flag;
            self.pending.push(text());
        }
    }

    #[inline]
    fn check_scaled_distance(&mut self, p: &Parameters, s: f64, who: &str, t: f64) {
        if !(self.quiet_range.0 <= s && s <= self.quiet_range.1) {
            self.check_scaled_distance_outside(p, s, who, t);
        }
    }

    /// [`Validity::check_scaled_distance`] of a distance outside the quiet range, which
    /// it then renews.
    #[inline(never)]
    fn check_scaled_distance_outside(&mut self, p: &Parameters, s: f64, who: &str, t: f64) {
        let (blast_model, wind_model, sound_speed) = (p.blast_model, p.wind_model, p.sound_speed);
        if blast_model == BlastModel::Sadovskiy && !(SADOVSKIY_RANGE.0..=SADOVSKIY_RANGE.1).contains(&s) {
            self.warn(WARN_SADOVSKIY, || format!(
                "validity: scaled distance S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is outside the range of Sadovskiy's fit [{}, {}]; the overpressure and duration are extrapolated",
                SADOVSKIY_RANGE.0, SADOVSKIY_RANGE.1
            ));
        }
        if blast_model == BlastModel::KingeryBulmash {
            let burst = super::blast::burst(p.burst_type);
            for q in Quantity::ALL {
                let (lo, hi) = kb::fit_range(burst, q);
                if !(lo..=hi).contains(&s) {
                    self.warn(WARN_KB << q.index(), || format!("validity: {} ({who}, t = {t} s)", kb::extrapolation_warning(burst, q, s)));
                }
            }
        }
        if wind_model != WindModel::None {
            if !(DEWEY_RANGE.0..=DEWEY_RANGE.1).contains(&s) {
                self.warn(WARN_DEWEY, || format!(
                    "validity: scaled distance S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is outside the range of Dewey's wind fits [{}, {}]; the wind is extrapolated",
                    DEWEY_RANGE.0, DEWEY_RANGE.1
                ));
            }
            // (Dewey's fits cost a logarithm and four exponentials: only until it warned,
            // and only nearer than the nearest distance found subsonic.)
            if self.warned & WARN_MACH == 0 && s < self.subsonic_from {
                let mach = DEWEY_MACH_SPEED * DeweyParams::at(s).vs / sound_speed;
                if mach >= 1.0 {
                    self.warn(WARN_MACH, || format!(
                        "validity: the peak blast wind at S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is Mach {mach:.3}; a constant drag coefficient needs subsonic wind (Mach < 1)"
                    ));
                } else {
                    self.subsonic_from = s;
                }
            }
        }
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        if blast_model == BlastModel::Sadovskiy && self.warned & WARN_SADOVSKIY == 0 {
            (lo, hi) = (lo.max(SADOVSKIY_RANGE.0), hi.min(SADOVSKIY_RANGE.1));
        }
        if blast_model == BlastModel::KingeryBulmash {
            let burst = super::blast::burst(p.burst_type);
            for q in Quantity::ALL {
                if self.warned & (WARN_KB << q.index()) == 0 {
                    let (a, b) = kb::fit_range(burst, q);
                    (lo, hi) = (lo.max(a), hi.min(b));
                }
            }
        }
        if wind_model != WindModel::None {
            if self.warned & WARN_DEWEY == 0 {
                (lo, hi) = (lo.max(DEWEY_RANGE.0), hi.min(DEWEY_RANGE.1));
            }
            if self.warned & WARN_MACH == 0 {
                lo = lo.max(self.subsonic_from);
            }
        }
        self.quiet_range = (lo, hi);
    }

    /// The checks at the position `x` of G (the run's start: the initial position, or the
    /// pose a host gives), named `who`.
    pub fn check_position(&mut self, p: &Parameters, model: &Model, x: Vector3<f64>, who: &str, t: f64) {
        if model.blast.is_none() {
            return;
        }
        let standoff = (x - Vector3::new(p.blast_x, p.blast_y, p.blast_z)).norm();
        let s = standoff / p.charge_mass.cbrt();
        self.check_scaled_distance(p, s, who, t);
        self.check_linear_decay(model, standoff, who, t);
    }

    /// The Kingery-Bulmash impulse at distance d needs the linear decay (b = 0, the
    /// duration stretched to 2 I_s / Ps): said once.
    fn check_linear_decay(&mut self, model: &Model, d: f64, who: &str, t: f64) {
        if self.warned & WARN_LINEAR != 0 {
            return;
        }
        let Some(front) = model.blast.as_ref().and_then(|b| b.arrival.kb.as_ref()) else { return };
        if front.at(d).decay == 0.0 {
            let z = d / front.w13;
            self.warn(WARN_LINEAR, || format!(
                "validity: at Z = {z:.4} m/kg^(1/3) ({who}, t = {t} s) the Kingery-Bulmash impulse is at least Ps t_d / 2, more than a decaying waveform carries: the waveform decays linearly (b = 0) over the duration 2 I_s / Ps"
            ));
        }
    }

    /// The checks at time t of every sphere the front has reached in `mode`, from the
    /// sphere centres' distances to the charge there.
    pub fn check_spheres(&mut self, p: &Parameters, model: &Model, mode: &Mode, distances: &[f64; 5], t: f64) {
        let Some(blast) = &model.blast else { return };
        let every = match p.blast_model {
            BlastModel::KingeryBulmash => WARN_DEWEY | WARN_MACH | WARN_KB_ALL | WARN_LINEAR,
            _ => WARN_SADOVSKIY | WARN_DEWEY | WARN_MACH,
        };
        if self.warned == every {
            return;
        }
        let w13 = blast.w13;
        let kingery_bulmash = blast.arrival.kb.is_some();
        for i in 0..5 {
            if mode.phase[i] != Phase::Ahead {
                self.check_scaled_distance(p, distances[i] / w13, SPHERE_NAMES[i], t);
                if kingery_bulmash {
                    self.check_linear_decay(model, distances[i], SPHERE_NAMES[i], t);
                }
            }
        }
    }
}
