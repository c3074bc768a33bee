//! The `external` law: flight software outside the process decides the valves (docs/sil.md).
//!
//! impulso listens on a TCP address, takes one connection, says HELLO (the thrusters and the
//! period), and at every control period sends SENSORS and waits for the COMMAND that answers
//! them (wire.rs). In lockstep the simulation waits for it (up to `timeout`); in real time it is
//! paced to the wall clock (`speed` simulated seconds per second), and a COMMAND that has not
//! come by the end of its period is late: the previous one is held, the late ones are counted,
//! and answers to past periods are dropped when they come. Every wait also watches the cancel
//! flag, and every read and write has a deadline (a message begun must be finished within
//! `timeout`, in lockstep by the answer's deadline), so a stuck flight software never wedges the
//! caller. A COMMAND that breaks the protocol (a reserved field not 0, a sequence that goes
//! back) stops the run with that reason.

use std::io::{ErrorKind, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use super::wire::{self, WireError};
use crate::error::{Error, Result};
pub use crate::spec::control::ExternalSpec;
use crate::spec::ThrusterSpec;

/// How often a wait looks at the cancel flag.
const POLL: Duration = Duration::from_millis(50);

/// What the exchange did over the run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExternalReport {
    pub exchanges: u64,
    /// Real time: periods whose answer came after their end (the previous command held).
    pub late: u64,
}

pub struct External {
    spec: ExternalSpec,
    stream: TcpStream,
    out: Vec<u8>,
    buf: Vec<u8>,
    seq: u64,
    /// The sequence of the last COMMAND read (0: none yet).
    answered: u64,
    started: Option<Instant>,
    pub report: ExternalReport,
}

fn failed(t: f64, what: impl std::fmt::Display) -> Error {
    Error::IntegrationFailed {
        t,
        reason: format!("flight software: {what}"),
    }
}

/// A wait longer than any run: what `later` saturates to.
const FAR: Duration = Duration::from_secs(1 << 32);

/// `x` s after `at`, saturating (a validated spec keeps `x` within 0..1e6 s, but a period's
/// `t / speed` may be longer than an Instant holds).
fn later(at: Instant, x: f64) -> Instant {
    let d = Duration::try_from_secs_f64(x).unwrap_or(FAR).min(FAR);
    at.checked_add(d).unwrap_or(at)
}

fn cancelled(cancel: Option<&AtomicBool>) -> bool {
    cancel.is_some_and(|c| c.load(Ordering::Relaxed))
}

impl External {
    /// Listens, takes one connection (within `wait`), and says HELLO with the thruster table
    /// the flight software is to believe (`specs`).
    pub fn connect(
        spec: &ExternalSpec,
        specs: &[ThrusterSpec],
        period: f64,
        min_on: f64,
        cancel: Option<&AtomicBool>,
    ) -> Result<Self> {
        let listener = TcpListener::bind(&spec.listen).map_err(|e| {
            Error::invalid(
                "control.external.listen",
                format!("cannot listen on {}: {e}", spec.listen),
            )
        })?;
        listener.set_nonblocking(true).map_err(|e| failed(0.0, e))?;
        let until = later(Instant::now(), spec.wait);
        let stream = loop {
            match listener.accept() {
                Ok((s, _)) => break s,
                Err(e) if e.kind() == ErrorKind::WouldBlock => {
                    if cancelled(cancel) {
                        return Err(Error::Cancelled { t: 0.0 });
                    }
                    if Instant::now() > until {
                        return Err(failed(
                            0.0,
                            format!(
                                "nothing connected to {} within {} s",
                                spec.listen, spec.wait
                            ),
                        ));
                    }
                    std::thread::sleep(POLL);
                }
                Err(e) => return Err(failed(0.0, e)),
            }
        };
        stream.set_nonblocking(false).map_err(|e| failed(0.0, e))?;
        stream.set_nodelay(true).map_err(|e| failed(0.0, e))?;
        stream
            .set_read_timeout(Some(POLL))
            .map_err(|e| failed(0.0, e))?;
        stream
            .set_write_timeout(Some(POLL))
            .map_err(|e| failed(0.0, e))?;
        let mut ext = External {
            spec: spec.clone(),
            stream,
            out: Vec::with_capacity(1024),
            buf: Vec::with_capacity(1024),
            seq: 0,
            answered: 0,
            started: None,
            report: ExternalReport::default(),
        };
        wire::frame(&mut ext.out, wire::HELLO, |b| {
            b.extend_from_slice(&(specs.len() as u32).to_le_bytes());
            b.extend_from_slice(&0u32.to_le_bytes());
            wire::put_f64s(b, &[period, min_on]);
            for t in specs {
                wire::put_f64s(b, &t.position_b);
                wire::put_f64s(b, &t.direction_b);
                wire::put_f64s(b, &[t.thrust, t.isp.unwrap_or(f64::NAN)]);
            }
        });
        ext.send(0.0, cancel)?;
        Ok(ext)
    }

    /// Sends the sensors of the period at `t` and fills `on` with the answer (or, late in real
    /// time, leaves the previous command in it). `period` is the control period, s.
    pub fn exchange(
        &mut self,
        t: f64,
        period: f64,
        sensors: &[f64; wire::SENSOR_FIELDS],
        on: &mut [f64],
        cancel: Option<&AtomicBool>,
    ) -> Result<()> {
        self.seq += 1;
        let seq = self.seq;
        let now = Instant::now();
        let deadline = if self.spec.realtime {
            // Tick k is due at started + t / speed: wait for it, then give the answer a period.
            let started = *self.started.get_or_insert(now);
            let due = later(started, t / self.spec.speed);
            // In slices, watching the cancel flag: at a low speed the wait may be long.
            loop {
                let now = Instant::now();
                if now >= due {
                    break;
                }
                if cancelled(cancel) {
                    return Err(Error::Cancelled { t });
                }
                std::thread::sleep((due - now).min(POLL));
            }
            later(due, period / self.spec.speed)
        } else {
            later(now, self.spec.timeout)
        };
        wire::frame(&mut self.out, wire::SENSORS, |b| {
            b.extend_from_slice(&seq.to_le_bytes());
            wire::put_f64s(b, sensors);
        });
        self.send(t, cancel)?;
        self.report.exchanges += 1;
        loop {
            match self.read_until(deadline, cancel) {
                Ok(Some(wire::COMMAND)) => {}
                Ok(Some(kind)) => {
                    return Err(failed(
                        t,
                        format!("sent a message of kind {kind} where a COMMAND was due"),
                    ))
                }
                Ok(None) if self.spec.realtime => {
                    self.report.late += 1;
                    return Ok(()); // the previous command holds
                }
                Ok(None) => {
                    return Err(failed(
                        t,
                        format!("no COMMAND within {} s", self.spec.timeout),
                    ))
                }
                Err(WireError::Io(e)) if e.kind() == ErrorKind::Interrupted => {
                    return Err(Error::Cancelled { t })
                }
                Err(WireError::Io(e)) => {
                    return Err(failed(t, format!("the connection failed: {e}")))
                }
                Err(WireError::Protocol(m)) => return Err(failed(t, m)),
            }
            let mut answer = [0.0; crate::actuators::thrusters::MAX_THRUSTERS];
            let answer = &mut answer[..on.len()];
            let got = wire::parse_command(&self.buf, answer).map_err(|e| match e {
                WireError::Protocol(m) => failed(t, m),
                WireError::Io(e) => failed(t, e),
            })?;
            if got <= self.answered || (got < seq && !self.spec.realtime) {
                // Lockstep answers every SENSORS in turn; in real time an answer may be late
                // (to a period gone by: dropped below), but never again or out of order.
                let after = if self.spec.realtime {
                    self.answered
                } else {
                    seq
                };
                return Err(failed(
                    t,
                    format!("COMMAND sequence {got} after {after}: a COMMAND answers the SENSORS of its sequence, once, in order"),
                ));
            }
            self.answered = got;
            if got < seq {
                continue; // a late answer to a period gone by
            }
            if got > seq {
                return Err(failed(
                    t,
                    format!("answered period {got} before it was sent (this is {seq})"),
                ));
            }
            for (k, &o) in answer.iter().enumerate() {
                if !(o.is_finite() && (0.0..=period).contains(&o)) {
                    return Err(failed(
                        t,
                        format!("on_time[{k}] = {o} is outside 0..{period} s (the control period)"),
                    ));
                }
            }
            on.copy_from_slice(answer);
            return Ok(());
        }
    }

    /// One whole message into `buf`: its kind, or None when `deadline` passed before its first
    /// byte. A message begun must be whole by the deadline in lockstep, within `timeout` of its
    /// first byte in real time (where a late answer is still read, to keep the stream in step).
    fn read_until(
        &mut self,
        deadline: Instant,
        cancel: Option<&AtomicBool>,
    ) -> std::result::Result<Option<u16>, WireError> {
        let mut h = [0u8; wire::HEADER];
        let Some(whole_by) = self.fill(&mut h, 0, deadline, None, cancel)? else {
            return Ok(None);
        };
        let (kind, length) = wire::parse_header(&h)?;
        let mut payload = std::mem::take(&mut self.buf);
        payload.resize(length, 0);
        let done = self.fill(&mut payload, wire::HEADER, deadline, Some(whole_by), cancel);
        self.buf = payload;
        done?;
        Ok(Some(kind))
    }

    /// Fills `buf` (the part of a message after its first `before` bytes) from the stream.
    /// `whole_by`: when the message must be whole (None: it begins here, and must begin by
    /// `first_by`; then None is returned if it has not, else when it must be whole).
    fn fill(
        &mut self,
        buf: &mut [u8],
        before: usize,
        first_by: Instant,
        mut whole_by: Option<Instant>,
        cancel: Option<&AtomicBool>,
    ) -> std::result::Result<Option<Instant>, WireError> {
        let mut got = 0;
        while got < buf.len() {
            match self.stream.read(&mut buf[got..]) {
                Ok(0) => {
                    return Err(WireError::Io(std::io::Error::new(
                        ErrorKind::UnexpectedEof,
                        "the flight software closed the connection",
                    )))
                }
                Ok(k) => {
                    if whole_by.is_none() {
                        whole_by = Some(if self.spec.realtime {
                            later(Instant::now(), self.spec.timeout)
                        } else {
                            first_by
                        });
                    }
                    got += k;
                }
                Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {
                    if cancelled(cancel) {
                        return Err(WireError::Io(std::io::Error::new(
                            ErrorKind::Interrupted,
                            "cancelled",
                        )));
                    }
                    let now = Instant::now();
                    match whole_by {
                        None if now >= first_by => return Ok(None),
                        Some(by) if now >= by => {
                            return Err(WireError::Protocol(format!(
                                "sent {} bytes of a message and not the rest within {} s \
                                 (a message is a {}-byte header and its payload)",
                                before + got,
                                self.spec.timeout,
                                wire::HEADER
                            )))
                        }
                        _ => {}
                    }
                }
                Err(e) if e.kind() == ErrorKind::Interrupted => {}
                Err(e) => return Err(WireError::Io(e)),
            }
        }
        Ok(Some(whole_by.unwrap_or(first_by)))
    }

    /// Writes `self.out` within `timeout`, watching the cancel flag (a flight software that
    /// stops reading fills the socket's buffer: the write would otherwise block for ever).
    fn send(&mut self, t: f64, cancel: Option<&AtomicBool>) -> Result<()> {
        let by = later(Instant::now(), self.spec.timeout);
        let mut sent = 0;
        while sent < self.out.len() {
            match self.stream.write(&self.out[sent..]) {
                Ok(0) => return Err(failed(t, "the connection failed: nothing could be written")),
                Ok(k) => sent += k,
                Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {
                    if cancelled(cancel) {
                        return Err(Error::Cancelled { t });
                    }
                    if Instant::now() >= by {
                        return Err(failed(
                            t,
                            format!("read nothing impulso sent for {} s", self.spec.timeout),
                        ));
                    }
                }
                Err(e) if e.kind() == ErrorKind::Interrupted => {}
                Err(e) => return Err(failed(t, format!("the connection failed: {e}"))),
            }
        }
        Ok(())
    }

    /// Says BYE (the run is over); a flight software already gone is no error.
    pub fn close(&mut self) {
        wire::frame(&mut self.out, wire::BYE, |_| {});
        let _ = self.send(f64::NAN, None);
    }
}
