//! FMU states (`fmi2GetFMUstate` & co.) and their byte format for
//! `fmi2SerializeFMUstate`/`fmi2DeSerializeFMUstate`.
//!
//! Format, all integers little-endian, every f64 as its IEEE-754 bits (so a round trip is
//! bit-exact):
//! ```text
//! magic "SHfmust\0" | u32 format version | u64 total length | u32 GUID length, GUID bytes
//! u8 instance state | f64 time | f64 start time | u8 has stop time, f64 stop time
//! u8 last step status
//! u32 value count, per value: u8 tag (0 Real, 1 Integer, 2 Boolean, 3 String) + payload
//!   (f64 | i32 | u8 | u32 length + UTF-8 bytes)
//! u32 input-derivative count, per entry: u32 value reference, f64 first, f64 second
//! u8 has model state, u32 length, f64 per element
//! u64 FNV-1a hash of all bytes before it
//! ```

use super::state_machine::InstanceState;
use super::types::fmi2Status;
use crate::cosim::{InputDerivatives, ModelDescription, Value, ValueReference, Values, ValuesError};

const MAGIC: &[u8; 8] = b"SHfmust\0";
const FORMAT_VERSION: u32 = 1;

/// Marks memory as a [`Snapshot`] behind an `fmi2FMUstate` pointer.
pub const SNAPSHOT_MARKER: u64 = u64::from_le_bytes(*b"SHstate\x01");

/// Everything that makes up the state of an instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub guid: &'static str,
    pub state: InstanceState,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_step_status: fmi2Status,
    pub values: Values,
    pub derivatives: InputDerivatives,
    /// `CoSimulation::state` of the model, if one was built.
    pub model_state: Option<Vec<f64>>,
}

/// Why bytes given to `fmi2DeSerializeFMUstate` are not an FMU state of this model.
/// `Display` gives the message the FMI layer logs.
#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotError {
    /// Shorter than the smallest state, or not starting with this library's magic bytes.
    BadMagic,
    /// Written by another version of the format.
    FormatVersion { found: u32 },
    /// The length in the header is not the length of the buffer.
    LengthMismatch { actual: usize, header: u64 },
    /// The checksum over the bytes does not match: the bytes were changed.
    Corrupt,
    /// The state was saved by a model with another GUID.
    ForeignGuid { found: String, expected: &'static str },
    /// The buffer ends inside a field.
    Truncated,
    /// The instance state code is none of the known states.
    BadInstanceState,
    /// The last-step status code is none of the FMI statuses.
    BadStepStatus,
    /// A string value is not UTF-8.
    StringNotUtf8,
    /// A value carries a type tag that is none of Real, Integer, Boolean, String.
    BadValueTag { tag: u8 },
    /// The values do not fit the variables of the model (count or type).
    Values(ValuesError),
    /// The model state claims more elements than the buffer holds.
    ModelStateTooLong,
    /// Bytes are left after the last field.
    TrailingBytes { count: usize },
}

impl std::fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SnapshotError::BadMagic => f.write_str("not a serialized FMU state of this library (bad magic or too short)"),
            SnapshotError::FormatVersion { found } => {
                write!(f, "serialized FMU state has format version {found}, expected {FORMAT_VERSION}")
            }
            SnapshotError::LengthMismatch { actual, header } => {
                write!(f, "serialized FMU state is {actual} bytes, its header says {header}")
            }
            SnapshotError::Corrupt => f.write_str("serialized FMU state is corrupt (checksum mismatch)"),
            SnapshotError::ForeignGuid { found, expected } => {
                write!(f, "serialized FMU state belongs to GUID {found}, this model is {expected}")
            }
            SnapshotError::Truncated => f.write_str("serialized FMU state is truncated"),
            SnapshotError::BadInstanceState => f.write_str("bad instance state"),
            SnapshotError::BadStepStatus => f.write_str("bad step status"),
            SnapshotError::StringNotUtf8 => f.write_str("string value is not UTF-8"),
            SnapshotError::BadValueTag { tag } => write!(f, "bad value tag {tag}"),
            SnapshotError::Values(e) => e.fmt(f),
            SnapshotError::ModelStateTooLong => f.write_str("model state longer than the buffer"),
            SnapshotError::TrailingBytes { count } => write!(f, "{count} unexpected bytes at the end"),
        }
    }
}

impl std::error::Error for SnapshotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SnapshotError::Values(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ValuesError> for SnapshotError {
    fn from(e: ValuesError) -> Self {
        SnapshotError::Values(e)
    }
}

/// What an `fmi2FMUstate` points at.
pub struct BoxedSnapshot {
    pub marker: u64,
    pub snapshot: Snapshot,
}

fn state_code(state: InstanceState) -> u8 {
    match state {
        InstanceState::Instantiated => 0,
        InstanceState::InitializationMode => 1,
        InstanceState::StepComplete => 2,
        InstanceState::StepFailed => 3,
        InstanceState::Terminated => 4,
        InstanceState::Error => 5,
    }
}

fn state_from_code(code: u8) -> Option<InstanceState> {
    Some(match code {
        0 => InstanceState::Instantiated,
        1 => InstanceState::InitializationMode,
        2 => InstanceState::StepComplete,
        3 => InstanceState::StepFailed,
        4 => InstanceState::Terminated,
        5 => InstanceState::Error,
        _ => return None,
    })
}

fn status_from_code(code: u8) -> Option<fmi2Status> {
    Some(match code {
        0 => fmi2Status::fmi2OK,
        1 => fmi2Status::fmi2Warning,
        2 => fmi2Status::fmi2Discard,
        3 => fmi2Status::fmi2Error,
        4 => fmi2Status::fmi2Fatal,
        5 => fmi2Status::fmi2Pending,
        _ => return None,
    })
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

impl Snapshot {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&0u64.to_le_bytes()); // total length, filled in below
        put_bytes(&mut out, self.guid.as_bytes());
        out.push(state_code(self.state));
        put_f64(&mut out, self.time);
        put_f64(&mut out, self.start_time);
        out.push(u8::from(self.stop_time.is_some()));
        put_f64(&mut out, self.stop_time.unwrap_or(0.0));
        out.push(self.last_step_status as u8);
        put_u32(&mut out, self.values.as_slice().len());
        for value in self.values.as_slice() {
            match value {
                Value::Real(x) => {
                    out.push(0);
                    put_f64(&mut out, *x);
                }
                Value::Integer(i) => {
                    out.push(1);
                    out.extend_from_slice(&i.to_le_bytes());
                }
                Value::Boolean(b) => {
                    out.push(2);
                    out.push(u8::from(*b));
                }
                Value::String(s) => {
                    out.push(3);
                    put_bytes(&mut out, s.as_bytes());
                }
            }
        }
        let derivatives: Vec<(ValueReference, [f64; 2])> = self.derivatives.iter().collect();
        put_u32(&mut out, derivatives.len());
        for (vr, [first, second]) in derivatives {
            out.extend_from_slice(&vr.get().to_le_bytes());
            put_f64(&mut out, first);
            put_f64(&mut out, second);
        }
        out.push(u8::from(self.model_state.is_some()));
        let model_state = self.model_state.as_deref().unwrap_or(&[]);
        put_u32(&mut out, model_state.len());
        for &x in model_state {
            put_f64(&mut out, x);
        }
        let total = (out.len() + 8) as u64;
        out[12..20].copy_from_slice(&total.to_le_bytes());
        let hash = fnv1a(&out);
        out.extend_from_slice(&hash.to_le_bytes());
        out
    }

    /// Parses bytes of [`Snapshot::to_bytes`] for a model of `description`; refuses
    /// anything truncated, corrupted, of another format version or of another model.
    pub fn from_bytes(bytes: &[u8], description: &'static ModelDescription) -> Result<Snapshot, SnapshotError> {
        if bytes.len() < 28 || &bytes[..8] != MAGIC {
            return Err(SnapshotError::BadMagic);
        }
        let mut reader = Reader { bytes, position: 8 };
        let version = reader.u32()?;
        if version != FORMAT_VERSION {
            return Err(SnapshotError::FormatVersion { found: version });
        }
        let total = reader.u64()?;
        if total != bytes.len() as u64 {
            return Err(SnapshotError::LengthMismatch { actual: bytes.len(), header: total });
        }
        let (body, hash) = bytes.split_at(bytes.len() - 8);
        let hash: [u8; 8] = hash.try_into().map_err(|_| SnapshotError::BadMagic)?;
        if fnv1a(body) != u64::from_le_bytes(hash) {
            return Err(SnapshotError::Corrupt);
        }
        reader.bytes = body;
        let guid = reader.bytes_field()?;
        if guid != description.guid.as_bytes() {
            return Err(SnapshotError::ForeignGuid {
                found: String::from_utf8_lossy(guid).into_owned(),
                expected: description.guid,
            });
        }
        let state = state_from_code(reader.u8()?).ok_or(SnapshotError::BadInstanceState)?;
        let time = reader.f64()?;
        let start_time = reader.f64()?;
        let has_stop = reader.u8()? != 0;
        let stop = reader.f64()?;
        let last_step_status = status_from_code(reader.u8()?).ok_or(SnapshotError::BadStepStatus)?;
        let count = reader.u32()? as usize;
        let mut slots = Vec::with_capacity(count.min(description.variables.len()));
        for _ in 0..count {
            slots.push(match reader.u8()? {
                0 => Value::Real(reader.f64()?),
                1 => Value::Integer(i32::from_le_bytes(reader.array()?)),
                2 => Value::Boolean(reader.u8()? != 0),
                3 => Value::String(
                    String::from_utf8(reader.bytes_field()?.to_vec()).map_err(|_| SnapshotError::StringNotUtf8)?,
                ),
                tag => return Err(SnapshotError::BadValueTag { tag }),
            });
        }
        let values = Values::from_slots(description, slots)?;
        let mut derivatives = InputDerivatives::default();
        for _ in 0..reader.u32()? {
            let vr = ValueReference::new(reader.u32()?);
            let (first, second) = (reader.f64()?, reader.f64()?);
            derivatives.set(vr, 1, first);
            derivatives.set(vr, 2, second);
        }
        let has_model_state = reader.u8()? != 0;
        let length = reader.u32()? as usize;
        if length > reader.remaining() / 8 {
            return Err(SnapshotError::ModelStateTooLong);
        }
        let model_state: Vec<f64> = (0..length).map(|_| reader.f64()).collect::<Result<_, _>>()?;
        if reader.remaining() != 0 {
            return Err(SnapshotError::TrailingBytes { count: reader.remaining() });
        }
        Ok(Snapshot {
            guid: description.guid,
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            last_step_status,
            values,
            derivatives,
            model_state: has_model_state.then_some(model_state),
        })
    }
}

fn put_f64(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_bits().to_le_bytes());
}

fn put_u32(out: &mut Vec<u8>, n: usize) {
    out.extend_from_slice(&u32::try_from(n).expect("fewer than 2^32 entries").to_le_bytes());
}

fn put_bytes(out: &mut Vec<u8>, bytes: &[u8]) {
    put_u32(out, bytes.len());
    out.extend_from_slice(bytes);
}

struct Reader<'a> {
    bytes: &'a [u8],
    position: usize,
}

impl<'a> Reader<'a> {
    fn remaining(&self) -> usize {
        self.bytes.len() - self.position
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        if n > self.remaining() {
            return Err(SnapshotError::Truncated);
        }
        let slice = &self.bytes[self.position..self.position + n];
        self.position += n;
        Ok(slice)
    }

    /// The next `N` bytes.
    fn array<const N: usize>(&mut self) -> Result<[u8; N], SnapshotError> {
        self.take(N)?.try_into().map_err(|_| SnapshotError::Truncated)
    }

    fn u8(&mut self) -> Result<u8, SnapshotError> {
        let [byte] = self.array()?;
        Ok(byte)
    }

    fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(self.u64()?))
    }

    fn bytes_field(&mut self) -> Result<&'a [u8], SnapshotError> {
        let n = self.u32()? as usize;
        self.take(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::generated::seated_human;

    fn sample() -> Snapshot {
        let mut values = Values::new(&seated_human::DESCRIPTION);
        values.set_real(seated_human::vr::SEAT_AZ, 0.1 + 0.2);
        values.set_real(seated_human::vr::L5S1_FC, -f64::MIN_POSITIVE);
        let mut derivatives = InputDerivatives::default();
        derivatives.set(seated_human::vr::SEAT_AZ, 1, 1.0 / 3.0);
        Snapshot {
            guid: seated_human::GUID,
            state: InstanceState::StepComplete,
            time: 0.1 * 3.0,
            start_time: 0.0,
            stop_time: Some(10.0),
            last_step_status: fmi2Status::fmi2OK,
            values,
            derivatives,
            model_state: Some(vec![1e-300, -0.0, std::f64::consts::PI]),
        }
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let snapshot = sample();
        let bytes = snapshot.to_bytes();
        let back = Snapshot::from_bytes(&bytes, &seated_human::DESCRIPTION).unwrap();
        assert_eq!(back.to_bytes(), bytes);
        assert_eq!(back.model_state.as_ref().unwrap()[1].to_bits(), (-0.0f64).to_bits());
        assert_eq!(back, snapshot);
    }

    #[test]
    fn corrupt_truncated_or_foreign_buffers_are_refused() {
        let bytes = sample().to_bytes();
        let mut flipped = bytes.clone();
        flipped[40] ^= 1;
        assert!(Snapshot::from_bytes(&flipped, &seated_human::DESCRIPTION).unwrap_err().to_string().contains("corrupt"));
        assert!(Snapshot::from_bytes(&bytes[..bytes.len() - 1], &seated_human::DESCRIPTION).is_err());
        assert!(Snapshot::from_bytes(&bytes[..10], &seated_human::DESCRIPTION).is_err());
        assert!(Snapshot::from_bytes(b"not a state at all, clearly not", &seated_human::DESCRIPTION).is_err());
    }
}
