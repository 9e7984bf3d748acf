//! The byte format of serialized FMU states, both ways: [`Writer`] appends little-endian
//! fields, [`Reader`] reads them back and refuses to read past the end. The layer writes
//! its header (tag, format version, GUID, mode, length) with them and a model its own
//! fields, so that one definition says how a number, a flag or a text is stored.
//!
//! Numbers are little-endian whatever the platform, an f64 its IEEE bits (so NaN payloads
//! and −0.0 survive), a flag one byte 0 or 1, a text its UTF-8 length as a u32 and then its
//! bytes.

/// Appends fields to a serialized state.
#[derive(Debug)]
pub struct Writer<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> Writer<'a> {
    /// A writer that appends to `out`.
    pub fn new(out: &'a mut Vec<u8>) -> Self {
        Self { out }
    }

    /// Raw bytes (a tag).
    pub fn bytes(&mut self, bytes: &[u8]) {
        self.out.extend_from_slice(bytes);
    }

    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.out.push(v);
    }

    /// A flag: one byte, 0 or 1.
    pub fn flag(&mut self, v: bool) {
        self.out.push(u8::from(v));
    }

    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }

    /// An i32.
    pub fn i32(&mut self, v: i32) {
        self.bytes(&v.to_le_bytes());
    }

    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }

    /// An i64.
    pub fn i64(&mut self, v: i64) {
        self.bytes(&v.to_le_bytes());
    }

    /// An f64, by its bits.
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }

    /// A text: its length in bytes (u32), then its UTF-8 bytes.
    ///
    /// # Panics
    /// If the text is 4 GiB or longer, which no name or value of a model is.
    pub fn text(&mut self, text: &str) {
        self.u32(u32::try_from(text.len()).expect("a text shorter than 4 GiB"));
        self.bytes(text.as_bytes());
    }
}

/// Reads little-endian fields from a byte slice, refusing to read past its end.
#[derive(Debug)]
pub struct Reader<'a> {
    /// The bytes.
    pub bytes: &'a [u8],
    /// Position of the next byte.
    pub at: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the first of `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|end| *end <= self.bytes.len())
            .ok_or_else(|| format!("it ends after {} bytes", self.bytes.len()))?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("take gave N bytes"))
    }

    /// One byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }

    /// A flag written by [`Writer::flag`]; `what` names it when the byte is neither 0 nor 1.
    pub fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("{what}: {other} is not a Boolean")),
        }
    }

    /// A u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    /// An i32.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }

    /// A u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    /// An i64.
    pub fn i64(&mut self) -> Result<i64, String> {
        Ok(i64::from_le_bytes(self.array()?))
    }

    /// An f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }

    /// A text written by [`Writer::text`]; `what` names it when it is not UTF-8.
    pub fn text(&mut self, what: &str) -> Result<String, String> {
        let n = self.u32()? as usize;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| format!("{what} is not UTF-8"))
    }

    /// Whether every byte was read.
    pub fn is_done(&self) -> bool {
        self.at == self.bytes.len()
    }
}

#[cfg(test)]
mod tests {
    use super::{Reader, Writer};

    #[test]
    fn every_field_reads_back_as_written() {
        let mut bytes = Vec::new();
        let mut w = Writer::new(&mut bytes);
        w.bytes(b"TAG");
        w.u8(7);
        w.flag(true);
        w.u32(0xdead_beef);
        w.i32(-5);
        w.u64(u64::MAX);
        w.i64(i64::MIN);
        w.f64(-0.0);
        w.f64(f64::NAN);
        w.text("road.source = ä");
        let mut r = Reader::new(&bytes);
        assert_eq!(r.take(3).unwrap(), b"TAG");
        assert_eq!(r.u8().unwrap(), 7);
        assert!(r.flag("f").unwrap());
        assert_eq!(r.u32().unwrap(), 0xdead_beef);
        assert_eq!(r.i32().unwrap(), -5);
        assert_eq!(r.u64().unwrap(), u64::MAX);
        assert_eq!(r.i64().unwrap(), i64::MIN);
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert!(r.f64().unwrap().is_nan());
        assert_eq!(r.text("t").unwrap(), "road.source = ä");
        assert!(r.is_done());
        assert_eq!(
            r.u8().unwrap_err(),
            format!("it ends after {} bytes", bytes.len())
        );
    }

    #[test]
    fn a_bad_flag_or_text_is_refused_by_name() {
        assert_eq!(
            Reader::new(&[2])
                .flag("the initialization flag")
                .unwrap_err(),
            "the initialization flag: 2 is not a Boolean"
        );
        assert_eq!(
            Reader::new(&[1, 0, 0, 0, 0xff]).text("a key").unwrap_err(),
            "a key is not UTF-8"
        );
        assert_eq!(
            Reader::new(&[9, 0, 0, 0, b'a']).text("a key").unwrap_err(),
            "it ends after 5 bytes"
        );
    }
}
