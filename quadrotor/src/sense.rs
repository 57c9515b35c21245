//! Sensing: what the controller sees of the true state.
//!
//! | sensor | behaviour |
//! |---|---|
//! | [`Perfect`] | measured = true state |
//! | [`Noisy`] | seeded Gaussian noise on chosen fields, held for `hold` s (Simulink Random Number, docs/PAPER.md §8.2), then an optional pure delay |

use std::collections::VecDeque;

use rand::SeedableRng;
use rand::rngs::StdRng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::error::{Error, non_negative, positive, steps_per};
use crate::model::{State, StateField};

/// Turns the true state into a measurement.
pub trait Sensor {
    /// Measurement at time `t` (called once per integration step, in order).
    fn measure(&mut self, t: f64, truth: &State) -> State;
    /// Forgets all history (noise samples, delay line) so a new run starts fresh.
    fn reset(&mut self) {}
}

/// Perfect sensing: the controller sees the true state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Perfect;

impl Sensor for Perfect {
    fn measure(&mut self, _t: f64, truth: &State) -> State {
        *truth
    }
}

/// Gaussian measurement noise, as a Simulink Random Number block (docs/PAPER.md §2 "paper Section 4" row, §8.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseConfig {
    /// Fields the noise is added to (Simulation 2: roll, pitch, yaw; rates stay noise-free).
    pub fields: Vec<StateField>,
    /// Variance of each sample in the field's unit squared (rad² for angles), as the Simulink
    /// block's "Variance" parameter. Reading (a): 0.001 rad²; reading (b): 0.001 deg² (docs/PAPER.md §8.2).
    pub variance: f64,
    /// Sample (hold) time, s: a new sample is drawn every `hold` seconds and held in between.
    /// Simulink's default 0.1 s (docs/PAPER.md §8.2).
    pub hold: f64,
}

impl NoiseConfig {
    /// Noise reading (a) of docs/PAPER.md §8.2: variance 0.001 rad² (σ = 0.0316 rad) on φ, θ, ψ, held 0.1 s.
    #[must_use]
    pub fn reading_a() -> Self {
        // Erginer & Altuğ §4: "0° mean and 0.001° variance", read as rad² (docs/PAPER.md §8.2 (a)).
        Self {
            fields: attitude_fields(),
            variance: 0.001,
            hold: 0.1,
        }
    }

    /// Noise reading (b) of docs/PAPER.md §8.2: variance 0.001 deg² (σ = 0.0316° = 5.5e-4 rad).
    #[must_use]
    pub fn reading_b() -> Self {
        let deg = std::f64::consts::PI / 180.0;
        Self {
            fields: attitude_fields(),
            variance: 0.001 * deg * deg,
            hold: 0.1,
        }
    }
}

fn attitude_fields() -> Vec<StateField> {
    vec![StateField::Roll, StateField::Pitch, StateField::Yaw]
}

/// Sensor options of a scenario.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorConfig {
    /// Measurement noise; `None` = noise-free.
    pub noise: Option<NoiseConfig>,
    /// Pure measurement delay, s (a whole multiple of dt; 0 = none).
    pub delay: f64,
}

/// Longest delay line, in integration steps (2²⁰ ≈ 1 million: 17 min at 1 ms, about 100 MB
/// of states when full): a pure delay is a few samples in practice, and anything longer would
/// only hold the initial state.
pub const MAX_DELAY_STEPS: usize = 1 << 20;

/// Entries a [`DelayLine`] reserves up front; a longer line grows as it fills.
const PREALLOCATED_DELAY: usize = 4096;

/// The delay of `delay` seconds in steps of `dt`: 0 for no delay, else a whole multiple of
/// `dt` of at most [`MAX_DELAY_STEPS`] steps.
///
/// # Errors
/// [`Error::InvalidParameter`] naming `name` for a negative, non-finite, fractional or too
/// long delay.
pub(crate) fn delay_steps(name: &'static str, delay: f64, dt: f64) -> Result<usize, Error> {
    non_negative(name, delay)?;
    if delay == 0.0 {
        return Ok(0);
    }
    let steps = steps_per(name, delay, dt)?;
    if steps > MAX_DELAY_STEPS {
        return Err(Error::InvalidParameter {
            name,
            value: delay,
            reason: "must be at most 2^20 integration steps (delay / dt)",
        });
    }
    Ok(steps)
}

/// A fixed-length delay line: `push` returns the value pushed `len` calls earlier (the first
/// value until the line has filled). Memory grows with the pushes up to `len + 1` values;
/// lines up to 4095 long are reserved up front and never allocate after construction.
#[derive(Debug, Clone, PartialEq)]
pub struct DelayLine<T> {
    buf: VecDeque<T>,
    len: usize,
    first: Option<T>,
}

impl<T: Copy> DelayLine<T> {
    /// A line delaying by `len` pushes.
    #[must_use]
    pub fn new(len: usize) -> Self {
        Self {
            buf: VecDeque::with_capacity(len.saturating_add(1).min(PREALLOCATED_DELAY)),
            len,
            first: None,
        }
    }

    /// Pushes `value`, returns the delayed one.
    pub fn push(&mut self, value: T) -> T {
        let first = *self.first.get_or_insert(value);
        self.buf.push_back(value);
        if self.buf.len() > self.len {
            self.buf.pop_front().unwrap_or(value)
        } else {
            first
        }
    }

    /// Empties the line.
    pub fn clear(&mut self) {
        self.buf.clear();
        self.first = None;
    }
}

/// Seeded noise with a hold time and an optional delay (docs/PAPER.md §8.2).
#[derive(Debug, Clone)]
pub struct Noisy {
    noise: Option<NoiseConfig>,
    std_dev: f64,
    seed: u64,
    rng: StdRng,
    held: [f64; 12],
    last_sample: Option<u64>,
    delay: DelayLine<State>,
}

impl Noisy {
    /// Builds the sensor for integration step `dt` and RNG `seed`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a negative variance, non-positive hold time, or a delay
    /// that is not a whole multiple of `dt` or longer than [`MAX_DELAY_STEPS`] steps.
    pub fn new(config: &SensorConfig, dt: f64, seed: u64) -> Result<Self, Error> {
        let mut std_dev = 0.0;
        if let Some(n) = &config.noise {
            non_negative("sensor.noise.variance", n.variance)?;
            positive("sensor.noise.hold", n.hold)?;
            std_dev = n.variance.sqrt();
        }
        let delay = delay_steps("sensor.delay", config.delay, dt)?;
        Ok(Self {
            noise: config.noise.clone(),
            std_dev,
            seed,
            rng: StdRng::seed_from_u64(seed),
            held: [0.0; 12],
            last_sample: None,
            delay: DelayLine::new(delay),
        })
    }
}

impl Sensor for Noisy {
    fn measure(&mut self, t: f64, truth: &State) -> State {
        let mut m = *truth;
        if let Some(noise) = &self.noise {
            // Index of the hold interval; the small offset keeps t = k·hold in interval k.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = (t / noise.hold + 1e-9).floor().max(0.0) as u64;
            if self.last_sample != Some(k) {
                self.last_sample = Some(k);
                for f in &noise.fields {
                    let z: f64 = StandardNormal.sample(&mut self.rng);
                    self.held[f.index()] = self.std_dev * z;
                }
            }
            for f in &noise.fields {
                m.set(*f, m.get(*f) + self.held[f.index()]);
            }
        }
        self.delay.push(m)
    }

    fn reset(&mut self) {
        self.rng = StdRng::seed_from_u64(self.seed);
        self.held = [0.0; 12];
        self.last_sample = None;
        self.delay.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_line_delays_by_len() {
        let mut d = DelayLine::new(2);
        assert_eq!([d.push(1), d.push(2), d.push(3), d.push(4)], [1, 1, 1, 2]);
        let mut z = DelayLine::new(0);
        assert_eq!(z.push(7), 7);
    }

    #[test]
    fn a_long_delay_line_fills_lazily_and_keeps_its_semantics() {
        let mut d = DelayLine::new(MAX_DELAY_STEPS);
        assert!(d.buf.capacity() <= PREALLOCATED_DELAY);
        assert_eq!(d.push(5u8), 5);
        for k in 0..10_000u32 {
            assert_eq!(d.push(u8::try_from(k % 200).unwrap()), 5);
        }
        assert!(d.buf.capacity() < 20_000, "grew with the pushes only");
        d.clear();
        assert_eq!(d.push(9), 9, "a cleared line starts from its next value");
    }

    #[test]
    fn an_absurd_delay_is_a_typed_error() {
        // Before the limit, 1e6 s at 1 ms reserved 10^9 states (96 GB) and aborted.
        let cfg = SensorConfig {
            noise: None,
            delay: 1e6,
        };
        let e = Noisy::new(&cfg, 0.001, 0).unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { name: "sensor.delay", value, .. } if value == 1e6),
            "{e}"
        );
        let ok = SensorConfig {
            noise: None,
            delay: 1.0,
        };
        assert!(Noisy::new(&ok, 0.001, 0).is_ok());
    }

    #[test]
    fn noise_is_held_and_has_the_configured_variance() {
        let cfg = SensorConfig {
            noise: Some(NoiseConfig::reading_a()),
            delay: 0.0,
        };
        let mut s = Noisy::new(&cfg, 0.001, 7).unwrap();
        let truth = State::default();
        let mut samples = Vec::new();
        for k in 0..200_000u32 {
            let m = s.measure(f64::from(k) * 0.001, &truth);
            assert_eq!(m.position.x, 0.0);
            assert_eq!(m.body_rates.z, 0.0);
            if k % 100 == 0 {
                samples.push(m.attitude.z);
            } else if k % 100 == 99 {
                assert_eq!(m.attitude.z, *samples.last().unwrap(), "held over 0.1 s");
            }
        }
        let n = samples.len() as f64;
        let var = samples.iter().map(|x| x * x).sum::<f64>() / n;
        assert!((var - 0.001).abs() < 0.0001, "variance {var}");
    }

    #[test]
    fn reset_replays_the_same_noise() {
        let cfg = SensorConfig {
            noise: Some(NoiseConfig::reading_b()),
            delay: 0.003,
        };
        let mut s = Noisy::new(&cfg, 0.001, 3).unwrap();
        let a: Vec<f64> = (0..500)
            .map(|k| s.measure(f64::from(k) * 1e-3, &State::default()).attitude.x)
            .collect();
        s.reset();
        let b: Vec<f64> = (0..500)
            .map(|k| s.measure(f64::from(k) * 1e-3, &State::default()).attitude.x)
            .collect();
        assert_eq!(a, b);
    }
}
