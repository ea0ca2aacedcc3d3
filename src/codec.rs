//! Little-endian byte writer and reader for the saved states: typed puts
//! and gets, so an encoder and its decoder read as the same list. A read
//! past the end is an error naming the byte, never a panic.

/// Appends little-endian values to a byte vector.
#[derive(Debug, Default)]
pub struct Writer {
    /// The bytes written so far.
    pub bytes: Vec<u8>,
}

impl Writer {
    /// An empty writer with room for `capacity` bytes.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            bytes: Vec::with_capacity(capacity),
        }
    }
    /// One byte.
    pub fn put_u8(&mut self, x: u8) {
        self.bytes.push(x);
    }
    /// Four bytes.
    pub fn put_u32(&mut self, x: u32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Eight bytes.
    pub fn put_u64(&mut self, x: u64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Eight bytes, the IEEE 754 bits.
    pub fn put_f64(&mut self, x: f64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Every value of `xs`, in order.
    pub fn put_f64s(&mut self, xs: &[f64]) {
        xs.iter().for_each(|&x| self.put_f64(x));
    }
    /// A count, then the values.
    pub fn put_f64_vec(&mut self, xs: &[f64]) {
        self.put_u64(xs.len() as u64);
        self.put_f64s(xs);
    }
    /// Raw bytes.
    pub fn put_bytes(&mut self, b: &[u8]) {
        self.bytes.extend_from_slice(b);
    }
}

/// Reads little-endian values from a byte slice; errors name `what`.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    /// Position of the next byte.
    pub pos: usize,
    what: &'static str,
}

impl<'a> Reader<'a> {
    /// A reader of `bytes` from `pos`; `what` names them in errors ("state payload").
    pub fn new(bytes: &'a [u8], pos: usize, what: &'static str) -> Self {
        Self { bytes, pos, what }
    }
    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.bytes.len().saturating_sub(self.pos)
    }
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let s = self
            .bytes
            .get(self.pos..self.pos.saturating_add(n))
            .ok_or_else(|| {
                format!(
                    "{} truncated at byte {} of {}",
                    self.what,
                    self.pos,
                    self.bytes.len()
                )
            })?;
        self.pos += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("take returns N bytes"))
    }
    /// One byte.
    pub fn get_u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    /// Four bytes.
    pub fn get_u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    /// Eight bytes.
    pub fn get_u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// Eight bytes as IEEE 754 bits.
    pub fn get_f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    /// `n` values.
    pub fn get_f64s(&mut self, n: usize) -> Result<Vec<f64>, String> {
        if n > self.remaining() / 8 {
            return Err(format!(
                "{}: {n} values announced at byte {}, only {} bytes left",
                self.what,
                self.pos,
                self.remaining()
            ));
        }
        (0..n).map(|_| self.get_f64()).collect()
    }
    /// A count, then the values ([`Writer::put_f64_vec`]).
    pub fn get_f64_vec(&mut self) -> Result<Vec<f64>, String> {
        let n = self.get_u64()?;
        self.get_f64s(usize::try_from(n).unwrap_or(usize::MAX))
    }
    /// An error unless every byte was read.
    pub fn finish(&self) -> Result<(), String> {
        match self.remaining() {
            0 => Ok(()),
            n => Err(format!("{} has {n} trailing bytes", self.what)),
        }
    }
}
