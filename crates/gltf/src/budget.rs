//! One memory budget per file: every byte read from disk, decoded from base64 or produced by reading an accessor
//! is charged before it is allocated, so no claim inside the file (a GLB header, an element count, a sparse
//! count) can make glint allocate more than the budget.

use crate::Problem;

/// The default budget: 1 GiB per file, far above any sample and far below what would hurt the machine.
pub const DEFAULT_MEMORY_BUDGET: u64 = 1 << 30;

/// The bytes a file may still use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct MemoryBudget {
    remaining: u64,
}

impl MemoryBudget {
    /// A budget of `bytes`.
    pub fn new(bytes: u64) -> Self {
        Self { remaining: bytes }
    }

    /// Takes `bytes` out of the budget, or fails naming `what` needed them.
    pub fn charge(&mut self, bytes: u64, what: &str) -> Result<(), Problem> {
        if bytes > self.remaining {
            return Err(Problem::Budget(format!(
                "{what} needs {bytes} bytes but only {} of the file's budget remain",
                self.remaining
            )));
        }
        self.remaining -= bytes;
        Ok(())
    }

    /// Charges `count` elements of `size` bytes each, with overflow-checked multiplication.
    pub fn charge_elements(&mut self, count: u64, size: u64, what: &str) -> Result<(), Problem> {
        let bytes = count
            .checked_mul(size)
            .ok_or_else(|| Problem::Budget(format!("{what}: {count} elements of {size} bytes overflow")))?;
        self.charge(bytes, what)
    }

    /// The bytes still available.
    pub fn remaining(&self) -> u64 {
        self.remaining
    }

    /// Gives back bytes charged for something that has been freed.
    pub fn refund(&mut self, bytes: u64) {
        self.remaining = self.remaining.saturating_add(bytes);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charges_beyond_the_budget_fail_and_overflow_is_caught() {
        let mut b = MemoryBudget::new(100);
        assert!(b.charge(60, "a").is_ok());
        assert!(b.charge(60, "b").is_err());
        assert!(b.charge(40, "c").is_ok());
        assert!(b.charge_elements(u64::MAX, 16, "huge").is_err());
        b.refund(10);
        assert!(b.charge(10, "d").is_ok());
    }
}
