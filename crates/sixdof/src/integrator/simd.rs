//! The width of the steps' vector arithmetic.
//!
//! A DOP853 step is, apart from its twelve evaluations of the right-hand
//! side, sums of stage derivatives: about 70 vector terms of N components a
//! step. Where the processor has AVX (x86-64 processors since 2011), the
//! step's code is compiled a second time for it, four doubles an
//! instruction instead of two, and chosen at run time. The results are the
//! same bit for bit: each component is the same IEEE multiplications and
//! additions in the same order (Rust never fuses a multiplication and an
//! addition), only more components at a time. The right-hand side is the
//! caller's, compiled as the rest of the program.

/// Which width the steps may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Width {
    /// AVX where the processor has it.
    Widest,
    /// The baseline instructions (SSE2 on x86-64), whatever the processor:
    /// for the test that both widths give the same bits.
    #[cfg_attr(not(test), allow(dead_code))]
    Baseline,
}

/// Whether the processor has AVX (detected once, then a load).
#[cfg(target_arch = "x86_64")]
#[inline]
pub(super) fn has_avx() -> bool {
    std::is_x86_feature_detected!("avx")
}
