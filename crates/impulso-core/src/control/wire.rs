//! The flight-software-in-the-loop wire format, version 1 (docs/sil.md; schema/sil-wire.json).
//!
//! Every message is a 12-byte header and a payload, little-endian:
//!
//! ```text
//! magic u32 = 0x4C495349 ("ISIL")   version u16 = 1   kind u16   length u32 (payload bytes)
//! ```
//! - `HELLO` (impulso → flight software, once): thrusters n u32, reserved u32, period f64,
//!   min_on_time f64, then per thruster position_b[3], direction_b[3], thrust, isp (NaN: none).
//! - `SENSORS` (impulso → flight software, every control period): seq u64, then 19 f64: t,
//!   q_eci_from_b[4] (scalar first), omega_b[3], r_eci[3], v_eci[3], b_field_b[3] (IGRF in body
//!   axes with the environment's magnetic field, else NaN), mass, mode (the scenario's schedule; NaN before any).
//! - `COMMAND` (flight software → impulso, the answer): seq u64 (the SENSORS' it answers), n u32,
//!   reserved u32, on_time[n] f64 (each valve's opening from the period's start, s).
//! - `BYE` (impulso → flight software, at the end): empty.

use std::io::{self, Read, Write};

pub const MAGIC: u32 = 0x4C49_5349;
pub const VERSION: u16 = 1;
pub const HEADER: usize = 12;
pub const HELLO: u16 = 1;
pub const SENSORS: u16 = 2;
pub const COMMAND: u16 = 3;
pub const BYE: u16 = 4;
/// f64 fields of a SENSORS payload after its seq.
pub const SENSOR_FIELDS: usize = 19;
/// The largest payload either side may send: a COMMAND for 64 thrusters is 528 bytes.
pub const MAX_PAYLOAD: usize = 4096;

pub fn header(kind: u16, length: usize) -> [u8; HEADER] {
    let mut h = [0u8; HEADER];
    h[0..4].copy_from_slice(&MAGIC.to_le_bytes());
    h[4..6].copy_from_slice(&VERSION.to_le_bytes());
    h[6..8].copy_from_slice(&kind.to_le_bytes());
    h[8..12].copy_from_slice(&(length as u32).to_le_bytes());
    h
}

/// A message into `out` (cleared first): its header, then the payload `body` writes.
pub fn frame(out: &mut Vec<u8>, kind: u16, body: impl FnOnce(&mut Vec<u8>)) {
    out.clear();
    out.extend_from_slice(&[0u8; HEADER]);
    body(out);
    let length = out.len() - HEADER;
    out[..HEADER].copy_from_slice(&header(kind, length));
}

pub fn put_f64s(out: &mut Vec<u8>, xs: &[f64]) {
    for x in xs {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

/// Why a message from the flight software cannot be taken.
#[derive(Debug)]
pub enum WireError {
    Io(io::Error),
    Protocol(String),
}

impl From<io::Error> for WireError {
    fn from(e: io::Error) -> Self {
        WireError::Io(e)
    }
}

/// A parsed header: (kind, payload length).
pub fn parse_header(h: &[u8; HEADER]) -> Result<(u16, usize), WireError> {
    let magic = u32::from_le_bytes(h[0..4].try_into().unwrap());
    let version = u16::from_le_bytes(h[4..6].try_into().unwrap());
    let kind = u16::from_le_bytes(h[6..8].try_into().unwrap());
    let length = u32::from_le_bytes(h[8..12].try_into().unwrap()) as usize;
    if magic != MAGIC {
        return Err(WireError::Protocol(format!(
            "not an impulso SIL message (magic {magic:#010x})"
        )));
    }
    if version != VERSION {
        return Err(WireError::Protocol(format!(
            "wire version {version}; this impulso speaks {VERSION}"
        )));
    }
    if length > MAX_PAYLOAD {
        return Err(WireError::Protocol(format!(
            "a {length}-byte payload is over the {MAX_PAYLOAD}-byte bound"
        )));
    }
    Ok((kind, length))
}

/// A COMMAND payload: (seq, on-times written into `on`).
pub fn parse_command(payload: &[u8], on: &mut [f64]) -> Result<u64, WireError> {
    if payload.len() < 16 {
        return Err(WireError::Protocol(format!(
            "a COMMAND needs at least 16 bytes, got {}",
            payload.len()
        )));
    }
    let seq = u64::from_le_bytes(payload[0..8].try_into().unwrap());
    let n = u32::from_le_bytes(payload[8..12].try_into().unwrap()) as usize;
    let reserved = u32::from_le_bytes(payload[12..16].try_into().unwrap());
    if reserved != 0 {
        return Err(WireError::Protocol(format!(
            "COMMAND with reserved = {reserved} (must be 0 in version {VERSION})"
        )));
    }
    if n != on.len() {
        return Err(WireError::Protocol(format!(
            "a COMMAND for {n} thrusters; the vehicle has {}",
            on.len()
        )));
    }
    if payload.len() != 16 + 8 * n {
        return Err(WireError::Protocol(format!(
            "a COMMAND for {n} thrusters is {} bytes, got {}",
            16 + 8 * n,
            payload.len()
        )));
    }
    for (k, o) in on.iter_mut().enumerate() {
        let at = 16 + 8 * k;
        *o = f64::from_le_bytes(payload[at..at + 8].try_into().unwrap());
    }
    Ok(seq)
}

/// Reads one whole message (header and payload into `buf`); its kind.
pub fn read_message(stream: &mut impl Read, buf: &mut Vec<u8>) -> Result<u16, WireError> {
    let mut h = [0u8; HEADER];
    stream.read_exact(&mut h)?;
    let (kind, length) = parse_header(&h)?;
    buf.resize(length, 0);
    stream.read_exact(buf)?;
    Ok(kind)
}

pub fn write_all(stream: &mut impl Write, bytes: &[u8]) -> io::Result<()> {
    stream.write_all(bytes)?;
    stream.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_command_round_trips_and_a_wrong_one_is_named() {
        let mut msg = Vec::new();
        frame(&mut msg, COMMAND, |b| {
            b.extend_from_slice(&7u64.to_le_bytes());
            b.extend_from_slice(&2u32.to_le_bytes());
            b.extend_from_slice(&0u32.to_le_bytes());
            put_f64s(b, &[0.01, 0.0]);
        });
        let mut cursor = io::Cursor::new(msg.clone());
        let mut buf = Vec::new();
        assert_eq!(read_message(&mut cursor, &mut buf).unwrap(), COMMAND);
        let mut on = [0.0; 2];
        assert_eq!(parse_command(&buf, &mut on).unwrap(), 7);
        assert_eq!(on, [0.01, 0.0]);
        let mut three = [0.0; 3];
        assert!(
            matches!(parse_command(&buf, &mut three), Err(WireError::Protocol(m)) if m.contains("3"))
        );
        msg[0] = 0;
        assert!(read_message(&mut io::Cursor::new(msg), &mut buf).is_err());
    }
}
